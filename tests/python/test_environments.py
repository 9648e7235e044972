"""The Python module's environments (python/skyroute) against the rules Gymnasium's
checker applies and against values worked out by hand on the corridor scenario of
tests/test_scenarios.h: from (0, 1) to (4, 1) straight east, rewards -1, -0.3 (the
reliable cell), -1, then +10 at the destination."""
import os
import subprocess
import tempfile
import unittest

import numpy as np

import skyroute
from corridor import CORRIDOR, write_corridor

EAST, WEST = 0, 2
SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PAPER = os.path.join(SOURCE, "scenarios", "paper.yaml")
BIN = os.environ.get("SKYROUTE_BIN_DIR", os.path.join(SOURCE, "build", "bin"))


class Corridor(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.path = self.scenario(200)

    def tearDown(self):
        self.dir.cleanup()

    def scenario(self, max_steps, name="corridor.yaml"):
        return write_corridor(os.path.join(self.dir.name, name), max_steps)


class SingleEnvironment(Corridor):
    def test_the_straight_route_pays_the_hand_computed_rewards_and_terminates(self):
        env = skyroute.make(self.path, seed=0)
        obs, info = env.reset(seed=0)
        self.assertEqual(obs.shape, env.observation_space.shape)
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(info, {})
        rewards, ends = [], []
        for _ in range(4):
            obs, reward, terminated, truncated, info = env.step(EAST)
            self.assertIsInstance(reward, float)
            self.assertTrue(env.observation_space.contains(obs))
            rewards.append(reward)
            ends.append((terminated, truncated))
        self.assertEqual(rewards, [-1.0, -0.3, -1.0, 10.0])
        self.assertEqual(ends, [(False, False)] * 3 + [(True, False)])
        self.assertEqual(info["cell"], 1 * 5 + 4)  # (4, 1), row-major
        self.assertEqual(info["length_m"], 100.0)

    def test_the_step_limit_truncates_without_terminating(self):
        env = skyroute.make(self.scenario(3), seed=0)
        env.reset()
        ends = [env.step(WEST)[2:4] for _ in range(3)]  # west of the start: refused moves
        self.assertEqual(ends, [(False, False), (False, False), (False, True)])

    def test_a_step_after_the_end_is_refused_until_reset(self):
        env = skyroute.make(self.scenario(1), seed=0)
        env.reset()
        env.step(EAST)
        with self.assertRaisesRegex(ValueError, "before a reset"):
            env.step(EAST)
        env.reset()
        self.assertEqual(env.step(EAST)[1], -1.0)

    def test_a_step_before_the_first_reset_is_refused(self):
        with self.assertRaisesRegex(ValueError, "step before reset"):
            skyroute.make(self.path).step(EAST)

    def test_bad_actions_raise_and_change_nothing(self):
        env = skyroute.make(self.path)
        env.reset()
        with self.assertRaisesRegex(ValueError, r"env 0: action 4 is outside the action set \(0..3\)"):
            env.step(4)
        with self.assertRaises(TypeError):
            env.step(1.0)
        self.assertEqual(env.step(EAST)[1], -1.0)  # still the first move

    def test_a_missing_scenario_raises_the_command_lines_message(self):
        with self.assertRaisesRegex(ValueError, "no-such.yaml"):
            skyroute.make(os.path.join(self.dir.name, "no-such.yaml"))

    def test_a_bad_key_names_file_line_and_key(self):
        path = os.path.join(self.dir.name, "bad.yaml")
        with open(path, "w") as f:
            f.write((CORRIDOR % 200).replace("max_steps", "max_stepz"))
        with self.assertRaisesRegex(ValueError, r"bad.yaml:7:\d+: .*max_stepz"):
            skyroute.make(path)


class Optimum(Corridor):
    def test_the_corridors_optimum_is_straight_east(self):
        best = skyroute.optimum(self.path)
        self.assertEqual(best["actions"], [EAST] * 4)
        self.assertEqual(best["path"], [(x, 1, 0) for x in range(5)])
        self.assertEqual(best["return"], sum([-1.0, -0.3, -1.0, 10.0]))
        self.assertTrue(best["reached_goal"])
        self.assertEqual(best["length_m"], 400.0)
        # (2, 1)'s centre is on the zone's edge: the cell is reliable (its reward), but the
        # path only touches the disc, so no length of it is inside (eq. 4)
        self.assertEqual(best["reliable_length_m"], 0.0)
        self.assertEqual(best["values"].shape, (15,))

    def test_its_actions_fly_the_same_return_in_the_environment(self):
        best = skyroute.optimum(PAPER)
        env = skyroute.make(PAPER)
        env.reset()
        paid, terminated = [], False
        for action in best["actions"]:
            _, reward, terminated, truncated, _ = env.step(action)
            paid.append(reward)
        self.assertTrue(terminated)
        self.assertEqual(sum(paid), best["return"])


class AgainstTrain(Corridor):
    """The command line's run of the same scenario, read back with read_results."""

    def train(self, scenario):
        out = os.path.join(self.dir.name, "out")
        subprocess.run([os.path.join(BIN, "skyroute"), "train", scenario, "--inproc",
                        "--algo", "qlearning,optimal", "--seeds", "1-2", "--out", out],
                       check=True, capture_output=True)
        return skyroute.read_results(out)

    def test_the_optimums_actions_earn_trains_optimal_return_to_the_bit(self):
        results = self.train(PAPER)
        per_seed = results["summary"]["algorithms"]["optimal"]["per_seed"]
        best = skyroute.optimum(PAPER)
        env = skyroute.make(PAPER)
        env.reset()
        paid = 0.0
        for action in best["actions"]:
            paid += env.step(action)[1]
        self.assertEqual([s["return"] for s in per_seed], [paid, paid])
        self.assertEqual(results["paths"][("optimal", 1)], best["path"])

    def test_evaluate_gives_table_ii_as_train_wrote_it(self):
        results = self.train(PAPER)
        written = results["summary"]["algorithms"]["optimal"]["per_seed"][0]
        metrics = skyroute.evaluate(skyroute.optimum(PAPER)["actions"], PAPER)
        self.assertGreaterEqual(len(metrics), 15)
        for key, value in metrics.items():
            if key != "optimal_return":
                self.assertEqual(value, written[key], key)
        half = skyroute.evaluate(skyroute.optimum(PAPER)["actions"][:10], PAPER)
        self.assertFalse(half["reached_goal"])
        self.assertEqual(half["steps"], 10)
        with self.assertRaisesRegex(ValueError, r"action 1 \(7\) is outside"):
            skyroute.evaluate([0, 7], PAPER)

    def test_read_results_gives_the_curves_and_paths_by_algorithm_and_seed(self):
        results = self.train(self.path)
        self.assertEqual(sorted(results["paths"]),
                         [("optimal", 1), ("optimal", 2), ("qlearning", 1), ("qlearning", 2)])
        self.assertEqual(results["paths"][("optimal", 1)], [(x, 1, 0) for x in range(5)])
        curve = results["curves"][("qlearning", 1)]
        self.assertEqual(list(curve["episode"]), list(range(len(curve["episode"]))))
        self.assertEqual(set(curve), {"episode", "return", "steps", "coverage_reliability",
                                      "epsilon"})
        self.assertIsNone(results["table"])
        self.assertEqual(results["weights"], {})
        with self.assertRaisesRegex(FileNotFoundError, "summary.json"):
            skyroute.read_results(self.dir.name)


class Fleet(Corridor):
    """Two UAVs along the corridor, A east and B west: they meet in (2, 1) after two
    moves, closer than the 100 m separation (the same cell); one cell apart (100 m) they
    are not. Each pays the corridor's -1, -0.3, -1, +10 and leaves the agents."""

    def fleet(self):
        path = os.path.join(self.dir.name, "fleet.yaml")
        with open(path, "w") as f:
            f.write((CORRIDOR % 200) + "fleet:\n  missions:\n"
                    "    - {id: A, start: [0, 1], goal: [4, 1]}\n"
                    "    - {id: B, start: [4, 1], goal: [0, 1]}\n")
        return skyroute.make_fleet(path, seed=0)

    def test_two_agents_meet_pay_and_leave(self):
        env = self.fleet()
        self.assertEqual(env.possible_agents, ["A", "B"])
        observations, infos = env.reset(seed=0)
        self.assertEqual(sorted(observations), ["A", "B"])
        self.assertEqual(infos["A"], {"cell": 5, "conflicts": []})
        self.assertTrue(env.observation_space("A").contains(observations["A"]))
        self.assertEqual(env.action_space("B").n, 4)
        paid, met = {"A": [], "B": []}, []
        for _ in range(4):
            observations, rewards, terminated, truncated, infos = env.step({"A": EAST, "B": WEST})
            for agent in rewards:
                paid[agent].append(rewards[agent])
            met.append(infos["A"]["conflicts"])
            self.assertEqual(infos["A"]["conflicts"] != [], infos["B"]["conflicts"] != [])
        self.assertEqual(paid, {"A": [-1.0, -0.3, -1.0, 10.0], "B": [-1.0, -0.3, -1.0, 10.0]})
        self.assertEqual(met, [[], ["B"], [], []])
        self.assertEqual(terminated, {"A": True, "B": True})
        self.assertEqual(env.agents, [])
        with self.assertRaisesRegex(ValueError, "call reset"):
            env.step({})

    def test_actions_must_name_the_agents_flying(self):
        env = self.fleet()
        env.reset()
        with self.assertRaisesRegex(ValueError, r"missing \['B'\]"):
            env.step({"A": EAST})
        with self.assertRaisesRegex(ValueError, "agent B: action 9 is outside"):
            env.step({"A": EAST, "B": 9})
        with self.assertRaises(TypeError):
            env.step({"A": EAST, "B": 0.5})
        self.assertEqual(env.step({"A": EAST, "B": WEST})[1], {"A": -1.0, "B": -1.0})

    def test_a_scenario_without_missions_is_refused(self):
        with self.assertRaisesRegex(ValueError, "no fleet"):
            skyroute.make_fleet(self.path)


class Render(Corridor):
    def test_the_map_with_the_paths_is_an_rgb_array(self):
        envs = skyroute.make_vector(self.path, num_envs=2)
        envs.reset()
        before = envs.render()
        self.assertEqual(before.dtype, np.uint8)
        self.assertEqual(before.ndim, 3)
        self.assertEqual(before.shape[2], 3)
        self.assertEqual(before.shape[1], 800)
        envs.step(np.array([EAST, EAST]))
        after = envs.render()
        self.assertEqual(after.shape, before.shape)
        self.assertTrue((after != before).any())  # the paths grew
        self.assertIsNone(skyroute.make(self.path, render_mode=None).render())
        with self.assertRaisesRegex(ValueError, "render_mode"):
            skyroute.make(self.path, render_mode="human")


class VectorEnvironment(Corridor):
    def test_shapes_dtypes_and_spaces(self):
        envs = skyroute.make_vector(self.path, num_envs=3, seed=5)
        obs, infos = envs.reset(seed=5)
        self.assertEqual(obs.shape, (3, envs.single_observation_space.shape[0]))
        self.assertEqual(obs.dtype, np.float32)
        self.assertEqual(envs.single_action_space.n, 4)
        self.assertTrue(envs.observation_space.contains(obs))
        obs, rewards, terminated, truncated, infos = envs.step(np.array([0, 1, 2]))
        self.assertEqual(rewards.dtype, np.float64)
        self.assertEqual(terminated.dtype, np.bool_)
        self.assertEqual(truncated.dtype, np.bool_)
        self.assertEqual(rewards.shape, (3,))
        self.assertTrue(envs.observation_space.contains(obs))
        for key in skyroute.INFO_KEYS:
            self.assertEqual(infos[key].shape, (3,))
            self.assertTrue(infos["_" + key].all())

    def test_autoreset_on_the_step_after_the_end(self):
        envs = skyroute.make_vector(self.path, num_envs=2, seed=0)
        first, _ = envs.reset(seed=0)
        for _ in range(3):
            envs.step(np.array([EAST, WEST]))
        obs, rewards, terminated, truncated, _ = envs.step(np.array([EAST, WEST]))
        self.assertEqual(list(terminated), [True, False])
        obs, rewards, terminated, truncated, _ = envs.step(np.array([EAST, WEST]))
        np.testing.assert_array_equal(obs[0], first[0])  # the reset observation
        self.assertEqual(rewards[0], 0.0)
        self.assertFalse(terminated[0] or truncated[0])
        self.assertEqual(envs.step(np.array([EAST, WEST]))[1][0], -1.0)  # a new episode

    def test_the_batch_is_its_single_environments_slot_by_slot(self):
        rng = np.random.default_rng(7)
        envs = skyroute.make_vector(PAPER, num_envs=4, seed=10)
        singles = [skyroute.make(PAPER, seed=10 + i) for i in range(4)]
        batch_obs, _ = envs.reset(seed=10)
        for i, env in enumerate(singles):
            np.testing.assert_array_equal(env.reset(seed=10 + i)[0], batch_obs[i])
        ended = [False] * 4
        for _ in range(300):
            actions = rng.integers(0, 4, size=4)
            obs, rewards, terminated, truncated, _ = envs.step(actions)
            for i, env in enumerate(singles):
                if ended[i]:  # the batch resets by itself; the single one is told to
                    single_obs, single_reward = env.reset()[0], 0.0
                    single_end = (False, False)
                else:
                    single_obs, single_reward, *single_end, _ = env.step(int(actions[i]))
                np.testing.assert_array_equal(obs[i], single_obs)
                self.assertEqual(rewards[i], single_reward)
                self.assertEqual((terminated[i], truncated[i]), tuple(single_end))
                ended[i] = bool(terminated[i] or truncated[i])

    def test_the_same_seed_gives_the_same_episode(self):
        def episode():
            envs = skyroute.make_vector(PAPER, num_envs=8, seed=3)
            rng = np.random.default_rng(11)
            trace = [envs.reset(seed=3)[0]]
            for _ in range(200):
                obs, rewards, *_ = envs.step(rng.integers(0, 4, size=8))
                trace += [obs, rewards]
            return trace

        for a, b in zip(episode(), episode()):
            np.testing.assert_array_equal(a, b)

    def test_bad_action_batches_raise(self):
        envs = skyroute.make_vector(self.path, num_envs=2)
        envs.reset()
        with self.assertRaisesRegex(ValueError, r"shape \(2,\), got \(3,\)"):
            envs.step(np.array([0, 0, 0]))
        with self.assertRaisesRegex(TypeError, "integers"):
            envs.step(np.array([0.0, 1.0]))
        with self.assertRaisesRegex(ValueError, "env 1: action -1 is outside"):
            envs.step(np.array([0, -1]))
        with self.assertRaisesRegex(ValueError, "num_envs"):
            skyroute.make_vector(self.path, num_envs=0)


if __name__ == "__main__":
    unittest.main()
