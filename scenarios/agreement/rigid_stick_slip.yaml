# Agreement suite: a rigid block in stick-slip (peak table acceleration 3 m/s2 above the yield
# acceleration mu g = 1.96 m/s2): it sticks, slips both ways and sticks again every cycle.
name: agreement_rigid_stick_slip
description: rigid block, 1.4 Hz sine of 3 m/s2 over a 1.96 m/s2 yield level, stick-slip both ways
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.2, kinetic: 0.2}   # yield 0.2 g = 1.96 m/s2
excitation: {kind: sine, frequency: 1.4, amplitude: 3.0, duration: 6.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 3.0   # s
  zoom_end: 4.1     # s
  tolerances:
    # Native formulations on a rigid body: the same block solved exactly (events located to the
    # solver's 1e-9 relative tolerance), so they agree to rounding of the located event times:
    # 1e-6 m of sliding, 1e-6 s of event time and 1e-6 relative energy are well above that and
    # far below anything physical. Base acceleration jumps at each event: an event shifted by
    # dt_event puts one output row (2 ms) on the other side, hence the 1e-3 m/s2 RMS allowance.
    newmark:   &rigid_native
      nrmse_sliding_disp: 1.0e-6
      permanent_sliding_abs: 1.0e-6
      sliding_peak_to_peak_rel: 1.0e-6
      rms_base_acc: 1.0e-3
      event_shift_max: 1.0e-6
      events_unmatched: 0
      energy_friction_rel: 1.0e-6
      energy_input_rel: 1.0e-6
    decoupled: *rigid_native
    # Physics engines with a ~1 ms step: each transition smeared over a step or two (1 ms of
    # sliding at 0.3 m/s is 0.3 mm, a few % of the 15 mm peak-to-peak), hence 5 %; events within
    # 10 steps (0.01 s); base acceleration NRMSE 10 % for contact chatter.
    bullet: &rigid_physics
      nrmse_sliding_disp: 0.05
      sliding_peak_to_peak_rel: 0.05
      nrmse_base_acc: 0.10
      event_shift_max: 0.01
      energy_friction_rel: 0.05
    ode: *rigid_physics
