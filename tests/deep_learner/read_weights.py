#!/usr/bin/python3
"""Reads a skyroute deep learner's weights as a Python user would: torch.load of the
state dict into the modules of docs/deep_learners.md, then checks every row of a CSV
(greedy action, state value, inputs...) that the C++ learner wrote.

usage: read_weights.py dqn|ppo WEIGHTS.pt ROWS.csv
"""
import csv
import sys

import torch
from torch import nn

REWARD_SCALE = 10.0  # the corridor's largest reward magnitude (deepRewardScale)


class DuelingQ(nn.Module):
    def __init__(self, inputs, hidden, actions):
        super().__init__()
        self.hidden1 = nn.Linear(inputs, hidden)
        self.hidden2 = nn.Linear(hidden, hidden)
        self.value = nn.Linear(hidden, 1)
        self.advantage = nn.Linear(hidden, actions)

    def forward(self, x):
        h = torch.relu(self.hidden2(torch.relu(self.hidden1(x))))
        a = self.advantage(h)
        return self.value(h) + a - a.mean(1, keepdim=True)


class Mlp(nn.Module):
    def __init__(self, inputs, hidden, outputs):
        super().__init__()
        self.hidden1 = nn.Linear(inputs, hidden)
        self.hidden2 = nn.Linear(hidden, hidden)
        self.output = nn.Linear(hidden, outputs)

    def forward(self, x):
        return self.output(torch.relu(self.hidden2(torch.relu(self.hidden1(x)))))


class ActorCritic(nn.Module):
    def __init__(self, inputs, hidden, actions):
        super().__init__()
        self.actor = Mlp(inputs, hidden, actions)
        self.critic = Mlp(inputs, hidden, 1)


def main():
    algorithm, weights, rows_file = sys.argv[1:4]
    state = torch.load(weights)
    if algorithm == "dqn":
        hidden, inputs = state["hidden1.weight"].shape
        model = DuelingQ(inputs, hidden, state["advantage.weight"].shape[0])
    else:
        hidden, inputs = state["actor.hidden1.weight"].shape
        model = ActorCritic(inputs, hidden, state["actor.output.weight"].shape[0])
    model.load_state_dict(state)
    with open(rows_file) as f:
        rows = [[float(v) for v in row] for row in csv.reader(f)]
    if not rows:
        sys.exit("no rows")
    with torch.no_grad():
        for number, row in enumerate(rows):
            action, value = int(row[0]), row[1]
            x = torch.tensor([row[2:]], dtype=torch.float32)
            if algorithm == "dqn":
                q = model(x)[0]
                got_action, got_value = int(q.argmax()), float(q.max()) * REWARD_SCALE
            else:
                got_action = int(model.actor(x)[0].argmax())
                got_value = float(model.critic(x)[0, 0]) * REWARD_SCALE
            if got_action != action or abs(got_value - value) > 1e-4 * max(1.0, abs(value)):
                sys.exit(f"row {number}: C++ action {action} value {value}, "
                         f"Python action {got_action} value {got_value}")
    print(f"{len(rows)} rows agree")


if __name__ == "__main__":
    main()
