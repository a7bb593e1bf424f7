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
excitation: {kind: sine, frequency: 1.4, amplitude: 3.0, duration: 4.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 2.0   # s, a cycle at full amplitude (between the ramps)
  zoom_end: 3.1     # s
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
    # Physics engines, step h = 1e-4 s (measured: sliding NRMSE 2.1e-7, permanent 4.5e-9 m, events
    # 0.20 ms bullet and 0.18 ms ode, heat 4.4e-7). mu_s = mu_k and the base sticks between slips, so
    # each sticking phase wipes out the velocity error: what is left is each transition one step off,
    # 1/2 da h^2 with da <= mu g + A = 5 m/s2, 2.5e-8 m, 4.5e-7 m over the 18 transitions: 1e-6 m,
    # and 1e-4 of the 22.6 mm peak-to-peak (2.3e-6 m) for the relative ones. Base acceleration: one
    # output row (2 ms) at each event is on the other side of its jump: NRMSE 1.4e-3 measured, 5e-3.
    bullet: &rigid_physics
      permanent_sliding_abs: 1.0e-6       # m
      nrmse_sliding_disp: 1.0e-4          # 1, of the sliding range
      sliding_peak_to_peak_rel: 1.0e-4    # 1
      nrmse_base_acc: 5.0e-3              # 1, of the base acceleration's range
      energy_friction_rel: 1.0e-4         # 1: the heat is mu N times the path slid
      # s: a transition lands on the 1e-4 s step and is seen at the end of the step after it
      # (2 steps, measured up to 0.23 ms); 5 steps leave room for a slow crossing of the yield level,
      # far below the 20 ms of the coefficient switched a step late (fixed, docs/engines.md).
      event_shift_max: 5.0e-4
      events_unmatched: 0   # count: every slip start and end is found, none extra
    ode: *rigid_physics
    # mujoco: the same figures as ode to three digits (sliding NRMSE 2.1e-7, events 0.18 ms).
    mujoco: *rigid_physics
    # dart at its default step, 2e-4 s (twice the others'; engines.dart.step): measured
    # peak-to-peak 5.9e-7, events within 0.37 ms, all 18 matched;
    # the shared bounds, events within three of its steps.
    dart:
      permanent_sliding_abs: 1.0e-6       # m
      nrmse_sliding_disp: 1.0e-4          # 1, of the sliding range
      sliding_peak_to_peak_rel: 1.0e-4    # 1
      nrmse_base_acc: 5.0e-3              # 1, of the base acceleration's range
      energy_friction_rel: 1.0e-4         # 1: the heat is mu N times the path slid
      event_shift_max: 6.0e-4             # s: three of dart's 2e-4 s steps (a transition seen up to 2.5 steps late)
      events_unmatched: 0   # count: every slip start and end is found, none extra
    # simbody (step 1e-4 s, the velocity-level Coulomb row on Simbody's tree): the same figures as ode
    # (sliding NRMSE 2.1e-7, peak-to-peak 3.9e-8, permanent 4.6e-9 m, heat 4.4e-7), events within
    # 0.199 ms: held to the issue's two steps (2e-4 s) instead of five.
    simbody:
      permanent_sliding_abs: 1.0e-6       # m
      nrmse_sliding_disp: 1.0e-4          # 1, of the sliding range
      sliding_peak_to_peak_rel: 1.0e-4    # 1
      nrmse_base_acc: 5.0e-3              # 1, of the base acceleration's range
      energy_friction_rel: 1.0e-4         # 1
      event_shift_max: 2.0e-4             # s, two steps: a transition seen at the end of the step after it
      events_unmatched: 0                 # count
