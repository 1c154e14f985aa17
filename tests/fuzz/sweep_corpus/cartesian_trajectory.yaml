base: base.yaml
parameters:
  - key: trajectory
    values:
      - {type: cartesian_circle, center: [-0.43634, 0.0, -0.32], normal: [-1.0, 0.0, 0.0], radius: 0.2, period: 10.0, tool_frame: tool0, posture: [0.0, 0.0, 1.2]}
