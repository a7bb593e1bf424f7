# Agreement suite: static friction above kinetic (mu_s 0.3 > mu_k 0.2). A slip starts only when the
# table's acceleration passes mu_s g = 2.94 m/s2 but then runs against the lower mu_k g = 1.96 m/s2,
# so the block keeps sliding on its own inertia after the table's acceleration has dropped (the
# study's observation).
name: agreement_static_above_kinetic
description: rigid block, mu_s 0.3 > mu_k 0.2, 1.4 Hz sine of 4 m/s2
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.3, kinetic: 0.2}   # yield 2.94 m/s2, sliding against 1.96 m/s2
excitation: {kind: sine, frequency: 1.4, amplitude: 4.0, duration: 6.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 3.0   # s
  zoom_end: 4.1     # s
  tolerances:
    # Native formulations on a rigid body: the same exact block solution (see rigid_stick_slip.yaml).
    newmark: &rigid_native
      nrmse_sliding_disp: 1.0e-6
      permanent_sliding_abs: 1.0e-6
      sliding_peak_to_peak_rel: 1.0e-6
      rms_base_acc: 1.0e-3
      event_shift_max: 1.0e-6
      events_unmatched: 0
      energy_friction_rel: 1.0e-6
      energy_input_rel: 1.0e-6
    decoupled: *rigid_native
    # Physics engines: how an engine switches from static to kinetic friction is where they differ
    # most (some have one coefficient); 10 % on sliding, events within 20 ms, 10 % of the heat.
    bullet: &rigid_physics
      nrmse_sliding_disp: 0.10
      sliding_peak_to_peak_rel: 0.10
      event_shift_max: 0.02
      energy_friction_rel: 0.10
    ode: *rigid_physics
