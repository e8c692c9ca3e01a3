# The Fig. 2 starts, every controller, epipoles estimated on the room (scenes/default.yaml) at
# sigma = 1 px with a 30 Hz camera: the measurement pipeline of config/sweeps/room_handover_s1.yaml
# (the planar-motion estimator, the near-goal hand-over to the resected camera, the third view of
# the depth correction), the same sim.seed (noise generator) for every controller. The depth
# correction is the SMC's step 2; the other laws do not read it (their measurement is the same).
# Success: issue 18's bound, |x| <= 2 cm and |phi| <= 1 deg at the end (140 s).
#   episervo compare config/compare/fig2_estimated.yaml -j 2    # -> out/fig2_estimated/
name: fig2_estimated
base: ../scenarios/analytic.yaml
starts: [[-3, -8, -30], [-4, -14, 0], [7, -18, 9]]   # fig2_a, fig2_b, fig2_c: [x_m, z_m, phi_deg]
seed: 1
set:
  scene: ../../scenes/default.yaml
  epipoles.source: estimated
  epipoles.estimator: planar
  epipoles.handover: resection
  camera.noise_px: 1
  camera.rate_hz: 30
  controller.depth_correction: true
  sim.duration_s: 140                  # step 2 runs after T = 100 s
success: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}
controllers:
  - {name: smc, type: epipolar_smc}
  - {name: ibvs}
  - {name: two_step}
  - {name: pbvs}
