# The same scenario on both engines, one row each (docs/engines.md).
base: short_bullet.yaml
parameters:
  - key: plant.type
    values: [bullet, mujoco]
