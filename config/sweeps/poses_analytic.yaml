# 200 random initial poses in front of the paper's workspace, analytic epipoles (eq. 5), no
# noise, the paper's gains, dt = 10 ms, 120 s. Success: |x| <= 1 cm and |phi| <= 0.5 deg at the end.
#   episervo sweep config/sweeps/poses_analytic.yaml            # -> out/poses_analytic/
name: poses_analytic
base: ../scenarios/analytic.yaml
trials: 200
seed: 1
vary:
  # per component [x_m, z_m, phi_deg]: x in [-8, 8] m, z in [-25, -6] m, phi in [-30, 30] deg
  robot.initial_pose: {uniform: [[-8, -25, -30], [8, -6, 30]]}
set:
  epipoles.source: analytic
  sim.dt_s: 0.01
  sim.duration_s: 120
success:
  max_abs_x_m: 0.01
  max_abs_phi_deg: 0.5
