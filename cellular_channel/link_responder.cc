#include "cellular_channel/link_responder.h"

#include <stdexcept>
#include <string>

namespace skyroute {

LinkReport answerLinkQuery(const LinkQuery& query, const RadioMap& radio) {
  LinkReport report;
  report.tick = query.tick;
  report.neighbours = radio.neighbours;
  const std::size_t slots = query.cells.size();
  const auto k = static_cast<std::size_t>(radio.neighbours);
  report.serving_site.assign(slots, -1);
  report.reliable.assign(slots, 0);
  report.links.assign(slots * k, LinkMeasurement{});
  if (!radio.outage_probability.empty()) report.outage_probability.assign(slots, 0.0);
  for (std::size_t i = 0; i < slots; ++i) {
    const std::int32_t cell = query.cells[i];
    if (cell == -1) continue;  // an idle slot
    if (cell < 0 || cell >= radio.stateCount()) {
      throw std::invalid_argument("link query for cell " + std::to_string(cell) +
                                  " outside the grid");
    }
    const CellLink link = radio.cellLink(cell);
    report.serving_site[i] = link.serving_site;
    report.reliable[i] = link.reliable ? 1 : 0;
    for (std::size_t j = 0; j < k; ++j) report.links[i * k + j] = link.links[j];
    if (!report.outage_probability.empty()) report.outage_probability[i] = link.outage_probability;
  }
  return report;
}

}  // namespace skyroute
