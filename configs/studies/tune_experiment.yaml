# Tuning the paper's experiment: beta, K_c and R_c of the saturated law on the Bullet PERA
# (configs/bullet_experiment.yaml: friction, 16-bit encoders, the paper's model in the
# controller), alpha kept (it sets the torque bound). The objective is the worst case of the
# max abs error after 10 s over the nominal run and four variations of the real robot: half and
# double the viscous friction, a tick of sensor delay, and a 0.2 kg payload at the tool frame
# that the controller's model does not know. Hard constraints: no clamped tick, the
# torque certificate holding in every run, no failed run.
#   pera tune configs/studies/tune_experiment.yaml --out runs/tune_experiment
base: ../bullet_experiment.yaml
free:
  controller.beta: {min: [100.0, 25.0, 30.0], max: [1600.0, 400.0, 480.0]}
  controller.K_c: {min: [3.0, 2.0, 20.0], max: [300.0, 200.0, 2000.0]}
  controller.R_c: {min: [1.0e-5, 1.0e-6, 0.045], max: [1.0e-3, 1.0e-4, 4.5]}
objective: max_abs_error_after_settle
variations:
  - {plant.friction.viscous: [0.05, 0.05, 0.05]}
  - {plant.friction.viscous: [0.2, 0.2, 0.2]}
  - {plant.sensors.delay_ticks: 1}
  - {plant.payload.mass: 0.2}
budget: 160
seed: 1
