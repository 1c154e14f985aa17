# The paper's law against the baselines on the paper's experiment (configs/bullet_experiment.yaml:
# the physical PERA on Bullet, friction, 16-bit encoders, the paper's model in the controller),
# each under the same torque limits: pera sweep configs/studies/baselines.yaml --out DIR
#
# Gains for the same closed-loop bandwidth as the law (docs/baselines.md): the law linearised
# about z = 0 is a lead compensator whose high-frequency stiffness is alpha beta, so the PD's
# K_p = alpha beta = [4400, 200, 720] N m/rad and K_d = 2 sqrt(K_p M_ii) (critically damped with
# the controller model's M at the circle, M_ii = [0.054, 0.42336, 0.02]); computed torque gets
# omega = sqrt(alpha beta / M_ii) = [285.4, 21.74, 189.7] rad/s: K_p = omega^2, K_d = 2 omega.
base: ../bullet_experiment.yaml
parameters:
  - key: controller
    values:
      - {type: saturated, model: paper, alpha: [11.0, 2.0, 6.0], beta: [400.0, 100.0, 120.0],
         K_c: [30.0, 20.0, 200.0], R_c: [1.0e-4, 1.0e-5, 0.45]}
      - {type: pd_gravity, model: paper, K_p: [4400.0, 200.0, 720.0],
         K_d: [30.8286, 18.4035, 7.5895]}
      - {type: pd_gravity_filtered, model: paper, K_p: [4400.0, 200.0, 720.0],
         K_d: [30.8286, 18.4035, 7.5895], velocity_cutoff: 1000.0}
      - {type: computed_torque, model: paper, K_p: [81481.48, 472.41, 36000.0],
         K_d: [570.899, 43.47, 379.473]}
