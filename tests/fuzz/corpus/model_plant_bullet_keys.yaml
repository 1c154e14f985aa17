duration: 1.0
plant: {type: model, model: paper, integrator: rk4, collision_shapes: false, physics_step: 1e-3, friction: {viscous: [0.1, 0.1, 0.1]}, urdf: x.urdf, joint_limits: true}
initial_state: {q: [0, 0, 0]}
trajectory: {type: circle, radius: 0.2, period: 10}
controller: {type: saturated, model: paper, alpha: [11, 1.7, 6], beta: [40, 30, 30], K_c: [1, 2, 0.1], R_c: [0.4, 0.11, 0.5]}
