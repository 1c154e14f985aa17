# A 7-joint chain (tests/data/urdf/chain7.urdf) holding a pose on Bullet with designed gains:
# a loop of a fraction of a second, then a torque certificate whose bounds (metrics.certificate:
# full, --certificate) take a minute or more at the default budget (its radii about a second). The
# certificate-stop tests signal it there (tests/cli/cli_certificate_stop_test.cpp), and
# benchmarks/certificate_stop_latency.cpp times how soon the certificate stops.
name: chain7_hold
duration: 0.2             # s: the loop is not what these tests are about
control_period: 1.0e-3    # s
plant:
  type: bullet
  urdf: tests/data/urdf/chain7.urdf
initial_state:
  q: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
trajectory:
  type: hold
  q: [0.3, 0.5, 0.2, -0.6, 0.1, 0.8, 0.0]
controller:
  type: saturated
  model: urdf
  urdf: tests/data/urdf/chain7.urdf
  gains: auto
metrics:
  settle_time: 0.1        # s
output:
  dir: runs/chain7_hold
  snapshots:
    final: false
  figures: false
