"""Learners written in Python (python/skyroute/learners.py): trained in this process by
skyroute.train and as the learner process of a launched run (skyroute.LearnerNode,
`launch --learner-exe`), the same result files to the bit; hand-computed curves on the
corridor (corridor.py); a learner that raises or answers nonsense ends the
run naming it."""
import os
import subprocess
import sys
import tempfile
import unittest

import numpy as np

import skyroute
from corridor import write_corridor

SOURCE = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BIN = os.environ.get("SKYROUTE_BIN_DIR", os.path.join(SOURCE, "build", "bin"))
EXAMPLE = os.path.join(SOURCE, "examples", "python", "learner_node.py")
SMALL = os.path.join(SOURCE, "tests", "data", "small.yaml")
EAST = 0


# A learner that fails on purpose, at the call named by its class.
SCRIPT = """import sys
sys.path.insert(0, %r)
import skyroute
import learner_node


class Raising(learner_node.PyQLearning):
    def observe(self, *args):
        raise ValueError("boom in observe")


sys.exit(skyroute.LearnerNode({"py_qlearning": learner_node.PyQLearning,
                               "raising": Raising}).run())
"""


class AlwaysEast:
    """Flies east every step: 7.7 an episode on the corridor (-1, -0.3, -1, +10)."""

    def __init__(self, setup):
        self.setup = setup
        self.calls = []

    def begin_episode(self, env, episode, observation):
        assert observation.dtype == np.float32
        assert observation.shape == (self.setup.observation_size,)
        return EAST

    def observe(self, env, reward, observation, terminated, truncated):
        return None if terminated else EAST

    def greedy_action(self, observation):
        return EAST

    def exploration_rate(self, env):
        return 0.25

    def state_values(self):
        return np.arange(self.setup.world_states, dtype=np.float64)


class OutOfRange(AlwaysEast):
    def observe(self, env, reward, observation, terminated, truncated):
        return 9


class EastTogether:
    """AlwaysEast answering a tick at once; keeps what each act() was given."""

    def __init__(self, setup):
        self.setup = setup
        TOGETHER_CALLS.append(self)
        self.ticks = []

    def act(self, observations, rewards, terminations, truncations, starts, episodes):
        self.ticks.append((observations.copy(), rewards.copy(), terminations.copy(),
                           truncations.copy(), starts.copy(), episodes.copy()))
        return np.zeros(len(observations), dtype=np.int64) + EAST

    def greedy_action(self, observation):
        return EAST


TOGETHER_CALLS = []


class WrongShape(EastTogether):
    def act(self, *args):
        return np.zeros(5, dtype=np.int64)


class NoGreedy:
    def __init__(self, setup):
        pass

    def begin_episode(self, env, episode, observation):
        return EAST

    def observe(self, *args):
        return EAST


def run(*args):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path))
    return subprocess.run(list(args), capture_output=True, text=True, env=env, timeout=600)


def learner_exe(script):
    return f"{sys.executable} {script}"


class InProcess(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.corridor = write_corridor(os.path.join(self.dir.name, "corridor.yaml"),
                                       more="learning: {episodes: 3}\n")

    def tearDown(self):
        self.dir.cleanup()
        skyroute._skyroute.clear_learners()

    def out(self, name="out"):
        return os.path.join(self.dir.name, name)

    def test_a_scripted_learner_gives_its_hand_computed_curve_and_path(self):
        results = skyroute.train(self.corridor, "east,optimal", learners={"east": AlwaysEast},
                                 seeds=[1, 2], parallel_envs=2, out=self.out())
        for seed in (1, 2):
            curve = results["curves"][("east", seed)]
            np.testing.assert_array_equal(curve["episode"], [0, 1, 2])
            np.testing.assert_allclose(curve["return"], [7.7] * 3, rtol=0, atol=1e-12)
            np.testing.assert_array_equal(curve["steps"], [4, 4, 4])
            np.testing.assert_array_equal(curve["epsilon"], [0.25] * 3)
            self.assertEqual(results["paths"][("east", seed)],
                             [(x, 1, 0) for x in range(5)])
        east = results["summary"]["algorithms"]["east"]
        optimal = results["summary"]["algorithms"]["optimal"]
        self.assertEqual([run["return"] for run in east["per_seed"]],
                         [run["return"] for run in optimal["per_seed"]])

    def test_a_learner_answering_a_tick_at_once_gets_the_rows_by_hand(self):
        TOGETHER_CALLS.clear()
        results = skyroute.train(self.corridor, "east", learners={"east": EastTogether},
                                 seeds=[1], parallel_envs=2, out=self.out())
        np.testing.assert_allclose(results["curves"][("east", 1)]["return"], [7.7] * 3,
                                   rtol=0, atol=1e-12)
        (learner,) = TOGETHER_CALLS
        # Episodes 0 and 1 side by side, then 2 in env 0 while env 1 is idle: 5 ticks
        # each (a start, then 4 moves).
        self.assertEqual(len(learner.ticks), 10)
        obs, rewards, terminations, truncations, starts, episodes = learner.ticks[0]
        self.assertEqual(obs.shape, (2, learner.setup.observation_size))
        self.assertEqual(obs.dtype, np.float32)
        np.testing.assert_array_equal(starts, [True, True])
        np.testing.assert_array_equal(episodes, [0, 1])
        np.testing.assert_array_equal(learner.ticks[1][1], [-1.0, -1.0])
        np.testing.assert_array_equal(learner.ticks[2][1], [-0.3, -0.3])
        np.testing.assert_array_equal(learner.ticks[4][1], [10.0, 10.0])
        np.testing.assert_array_equal(learner.ticks[4][2], [True, True])
        np.testing.assert_array_equal(learner.ticks[5][5], [2, -1])  # env 1 idle
        np.testing.assert_array_equal(learner.ticks[5][0][1], 0.0)  # and its row zeros
        np.testing.assert_array_equal(learner.ticks[9][2], [True, False])
        self.assertFalse(truncations.any())

    def test_the_batch_form_of_the_example_gives_the_per_environment_bits(self):
        sys.path.insert(0, os.path.dirname(EXAMPLE))
        import learner_node
        results = skyroute.train(SMALL, "py_qlearning,py_qlearning_batch",
                                 learners=learner_node.LEARNERS, seeds="1-2",
                                 parallel_envs=3, out=self.out())
        for seed in (1, 2):
            each = results["curves"][("py_qlearning", seed)]
            together = results["curves"][("py_qlearning_batch", seed)]
            for key in each:
                np.testing.assert_array_equal(each[key], together[key])
            self.assertEqual(results["paths"][("py_qlearning", seed)],
                             results["paths"][("py_qlearning_batch", seed)])

    def test_bad_learners_are_named(self):
        with self.assertRaisesRegex(RuntimeError,
                                    r"learner 'bad': observe returned 9, not an action in 0\.\.3"):
            skyroute.train(self.corridor, "bad", learners={"bad": OutOfRange}, seeds=[1])
        with self.assertRaisesRegex(ValueError,
                                    "learner 'nogreedy': the Python object has no method "
                                    "greedy_action"):
            skyroute.train(self.corridor, "nogreedy", learners={"nogreedy": NoGreedy}, seeds=[1])
        with self.assertRaisesRegex(RuntimeError,
                                    r"learner 'wrong': act returned 'array\(\[0, 0, 0, 0, 0\]\)', "
                                    "not 2 integer actions"):
            skyroute.train(self.corridor, "wrong", learners={"wrong": WrongShape}, seeds=[1],
                           parallel_envs=2)
        with self.assertRaisesRegex(ValueError, "a name of skyroute's own algorithms"):
            skyroute.train(self.corridor, "qlearning", learners={"qlearning": AlwaysEast})
        with self.assertRaisesRegex(ValueError, "a name is a-z, 0-9 and _"):
            skyroute.train(self.corridor, "My-East", learners={"My-East": AlwaysEast})
        with self.assertRaisesRegex(ValueError, "unknown algorithm 'elsewhere'"):
            skyroute.train(self.corridor, "elsewhere")

    def test_an_exception_in_the_learner_reaches_python_with_its_name(self):
        class Raising(AlwaysEast):
            def observe(self, *args):
                raise KeyError("lost key")

        with self.assertRaisesRegex(RuntimeError,
                                    "learner 'raising' raised in observe: KeyError: 'lost key'"):
            skyroute.train(self.corridor, "raising", learners={"raising": Raising}, seeds=[1])


class OverDds(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def path(self, name):
        return os.path.join(self.dir.name, name)

    def launch(self, *args, exe=EXAMPLE):
        return run(os.path.join(BIN, "skyroute"), "launch", SMALL, "--learner-exe",
                   learner_exe(exe), *args)

    def test_the_launched_python_learner_gives_the_in_process_bits_recorded_and_drawn(self):
        common = ["--algo", "py_qlearning,py_qlearning_batch,qlearning,optimal", "--seeds", "1-2",
                  "--parallel-envs", "2"]
        dist = self.launch(*common, "--out", self.path("dist"), "--record", self.path("run.db"))
        self.assertEqual(dist.returncode, 0, dist.stdout + dist.stderr)
        self.assertIn("distributed run", dist.stdout)
        inproc = run(sys.executable, EXAMPLE, "--inproc", SMALL, *common,
                     "--out", self.path("inproc"))
        self.assertEqual(inproc.returncode, 0, inproc.stdout + inproc.stderr)
        for name in ("curves.csv", "paths.csv", "summary.json"):
            with open(os.path.join(self.path("dist"), name), "rb") as a, \
                    open(os.path.join(self.path("inproc"), name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)
        results = skyroute.read_results(self.path("dist"))
        self.assertEqual(len(results["curves"][("py_qlearning", 1)]["episode"]), 200)
        # The Python learner's curve is its own, not the C++ Q-learner's.
        self.assertNotEqual(list(results["curves"][("py_qlearning", 1)]["return"]),
                            list(results["curves"][("qlearning", 1)]["return"]))
        figures = run(os.path.join(BIN, "skyroute"), "render", self.path("run.db"),
                      "--out", self.path("figures"))
        self.assertEqual(figures.returncode, 0, figures.stdout + figures.stderr)
        with open(os.path.join(self.path("figures"), "table.csv")) as table:
            self.assertIn("py_qlearning", table.read())

    def test_a_name_the_learner_process_does_not_serve_is_refused_by_it(self):
        o = self.launch("--algo", "nope", "--seeds", "1")
        self.assertEqual(o.returncode, 2, o.stdout + o.stderr)  # bad input, as it is
        self.assertIn("skyroute-learner exited with status 2", o.stderr)
        self.assertIn("error: unknown learner 'nope'", o.stderr)

    def test_a_raising_learner_ends_the_run_naming_it(self):
        script = self.path("raising.py")
        with open(script, "w") as f:
            f.write(SCRIPT % os.path.dirname(EXAMPLE))
        o = self.launch("--algo", "raising", "--seeds", "1", "--out", self.path("o"), exe=script)
        self.assertEqual(o.returncode, 1, o.stdout + o.stderr)
        self.assertIn("skyroute-learner", o.stdout + o.stderr)
        with open(os.path.join(self.path("o"), "logs", "skyroute-learner.log")) as f:
            self.assertIn("learner 'raising' raised in observe: ValueError: boom in observe",
                          f.read())
        self.assertFalse(os.path.exists(os.path.join(self.path("o"), "summary.json")))

    def test_the_learner_process_has_help(self):
        o = run(sys.executable, EXAMPLE, "--help")
        self.assertEqual(o.returncode, 0, o.stderr)
        self.assertIn("--learner-exe", o.stdout)
        self.assertIn("--run-id", o.stdout)


if __name__ == "__main__":
    unittest.main()
