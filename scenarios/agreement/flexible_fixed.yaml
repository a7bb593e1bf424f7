# Agreement suite: the study's flexible body (reconstructed, scenarios/botero_romo_fixed.yaml)
# bolted to the table, 6 s of its 1.4 Hz, 4.5 m/s2 sine. With the base fixed, the decoupled
# formulation's first step is the coupled one's whole problem: plate accelerations must be identical.
# newmark takes the body as rigid (every plate moves with the base): reported, not judged.
name: agreement_flexible_fixed
description: study body, fixed base, 1.4 Hz sine of 4.5 m/s2 for 6 s
body:
  kind: lumped
  base: {mass: 40.0, size: [0.60, 0.50, 0.08]}     # kg; m (the reference study's reconstructed body)
  plates:                                          # bottom to top; height: centre above base top, m
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.25}
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.50}
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.75}
  rods: {count: 2, diameter: 0.014, youngs_modulus: 200.0e9, spacing: 0.20}   # m, Pa, m
  stiffness: cantilever
  damping: {kind: rayleigh, ratio: 0.02}           # on modes 1 and 2
interface:
  condition: fixed
excitation: {kind: sine, frequency: 1.4, amplitude: 4.5, duration: 6.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.001}   # s, resolves the 31.8 Hz second mode
compare:
  reference: coupled
  zoom_start: 3.0   # s
  zoom_end: 4.1     # s
  tolerances:
    # The same fixed-base solution: agreement to rounding. 1e-9 m/s2 RMS against accelerations of
    # a few m/s2 is a relative 1e-9, well above double rounding; sliding is 0 for both.
    decoupled:
      rms_base_acc: 1.0e-9
      rms_plate_acc: 1.0e-9
      rms_sliding_disp: 0.0
    # Physics engines: the rods become joints or a flexible chain; 10 % of the range on the plate
    # accelerations (the second mode at 31.8 Hz is where a discretised body differs most), base
    # acceleration 1 % (it is the table's, 0.09 m/s2 of a 9 m/s2 range), no sliding beyond 0.1 mm.
    bullet: &flexible_physics
      nrmse_plate_acc: 0.10
      nrmse_base_acc: 0.01
      rms_sliding_disp: 1.0e-4
    ode: *flexible_physics
