"""Upright: PDF posture control, after "Upright Posture Stabilization by
Ground Reaction Force Control", and the bench that proves it.

One package, three parts, each importable on its own:

- `upright.lib`: the C controller library through its ctypes binding (both
  variants, float and fixed point, the same compiled code as the firmware);
- `upright.rig`: the Box2D test rig (plate, foot, body, motor, encoder and
  loadcells); it knows nothing of the harness;
- `upright.hil`: the harness that runs a device under test against the rig
  and reports like the paper's figures; its command line is `upright`
  (or `python -m upright`).
"""

__version__ = "0.1.0"
