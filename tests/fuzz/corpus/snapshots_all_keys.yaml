duration: 2.0
plant: {type: model, model: paper}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
output:
  dir: runs/snap
  decimation: 10
  figures: false
  snapshots:
    times: [0.0, 0.5, 2.0]
    every: 0.5
    final: false
    views: [side, 3d]
    width: 320
    height: 240
    camera_3d:
      target: [0.0, 0.0, 0.3]
      azimuth_deg: -45.0
      elevation_deg: 20.0
      distance: 1.5
      fov_deg: 40.0
    camera_side:
      target: [0.0, 0.0, 0.2]
      height: 1.0
