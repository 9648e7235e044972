#include "common/mission_draw.h"

#include "common/state_moves.h"

namespace skyroute {
namespace {

bool sameCell(Cell a, Cell b) {
  return a.x == b.x && a.y == b.y;
}

bool among(const std::vector<Cell>& cells, Cell c) {
  for (Cell n : cells)
    if (sameCell(n, c)) return true;
  return false;
}

}  // namespace

bool isNoFlyCell(const Scenario& s, Cell c) {
  return among(s.no_fly, c);
}

std::vector<Mission> drawMissions(const Scenario& s, const MissionDraw& draw, Rng& rng) {
  std::vector<Mission> missions;
  std::vector<Point> takeoffs;
  const MapRegions regions(s);
  const auto cells = static_cast<std::uint32_t>(s.grid.cellCount());
  for (long long tries = 0; static_cast<int>(missions.size()) < draw.count; ++tries) {
    if (tries > 1000LL * draw.count) break;
    const Cell a = s.grid.cellAt(static_cast<int>(rng.below(cells)));
    const Cell b = s.grid.cellAt(static_cast<int>(rng.below(cells)));
    const Point pa = s.grid.center(a);
    if (isNoFlyCell(s, a) || isNoFlyCell(s, b) ||
        distance(pa, s.grid.center(b)) < draw.min_trip_m || sameCell(a, b))
      continue;
    bool crowded = false;
    for (Point p : takeoffs) crowded = crowded || distance(p, pa) < draw.separation_m;
    if (crowded || among(draw.avoid, a) || among(draw.avoid, b) || !regions.connected(a, b))
      continue;
    Mission m{draw.id_prefix + std::to_string(missions.size() + 1), a, b, 0.0};
    m.start.z = m.goal.z = s.start_layer;
    missions.push_back(m);
    takeoffs.push_back(pa);
  }
  return missions;
}

std::vector<Cell> missionCells(const std::vector<Mission>& missions) {
  std::vector<Cell> cells;
  for (const Mission& m : missions) {
    cells.push_back(m.start);
    cells.push_back(m.goal);
  }
  return cells;
}

}  // namespace skyroute
