duration: 1.0
plant:
  type: model
  model: paper
initial_state:
  q: [0.0, 0.0, 0.0]
trajectory:
  type: circle
  radius: 0.2
  period: 10.0
controller:
  type: saturated
  model: paper
  alpha: [11.0, 1.7, 6.0]
  beta: [40.0, 30.0, 30.0]
  K_c: [1.0, 2.0, 0.1]
  R_c: [0.4, 0.11, 0.5]
output:
  snapshots:
    every: 0.001
    times: [-1, 1.5, 0.5]
    views: [3d, 3d]
    camera_3d: {azimuth_deg: -361, elevation_deg: 90, fov_deg: 200, distance: 0, target: [0, 0]}
    camera_side: {height: -1, target: [1, 2, 3, 4], width: 10}
