# The robot starts at 4 m/s straight at a vase 1.5 m from its margin: no input can brake or
# swerve in time, so it enters the margin whatever γ (tests/test_cli_run.py).
name: head_on
start: [-2.0, 0.0, 4.0, 0.0]
goal: [3.0, 2.0]
obstacles:
  - {type: vase, position: [0.0, 0.0], margin: 0.5}
