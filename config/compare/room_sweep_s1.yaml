# 100 random starts on the room, every controller: the trials of config/sweeps/room_handover_s1.yaml
# (its box x in [-8, 8] m, z in [-25, -6] m, phi in [-30, 30] deg, seed 7; epipoles estimated on
# scenes/default.yaml at sigma = 1 px, 30 Hz, the planar-motion estimator, the resection hand-over,
# the SMC's depth correction; 140 s), the same starts and noise for every controller.
# Success: issue 18's bound, |x| <= 2 cm and |phi| <= 1 deg at the end (the sweep's own, with
# 3 cm, 0.5 deg and |z| <= 15 cm, is the SMC's depth-corrected bound).
#   episervo compare config/compare/room_sweep_s1.yaml -j 2     # -> out/room_sweep_s1/
name: room_sweep_s1
sweep: ../sweeps/room_handover_s1.yaml
success: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}
controllers:
  - {name: smc, type: epipolar_smc}
  - {name: ibvs}
  - {name: two_step}
  - {name: pbvs}
