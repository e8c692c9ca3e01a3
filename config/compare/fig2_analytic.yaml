# The Fig. 2 starts of Becerra & Sagues, every controller, analytic epipoles (eq. 5, no noise).
# The base is the default SMC's analytic scenario (saturation switching, FOV-aware references);
# ibvs and two_step servo on the room's landmarks (exact projections), hence the scene.
# Success: issue 18's bound, |x| <= 2 cm and |phi| <= 1 deg at the end (120 s).
#   episervo compare config/compare/fig2_analytic.yaml -j 2     # -> out/fig2_analytic/
name: fig2_analytic
base: ../scenarios/analytic.yaml
starts: [[-3, -8, -30], [-4, -14, 0], [7, -18, 9]]   # fig2_a, fig2_b, fig2_c: [x_m, z_m, phi_deg]
set:
  scene: ../../scenes/default.yaml
success: {max_abs_x_m: 0.02, max_abs_phi_deg: 1}
controllers:
  - {name: smc, type: epipolar_smc}
  - {name: ibvs}
  - {name: two_step}
  - {name: pbvs}
