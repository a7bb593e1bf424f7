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
excitation: {kind: sine, frequency: 1.4, amplitude: 4.0, duration: 4.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 2.0   # s, a cycle at full amplitude (between the ramps)
  zoom_end: 3.1     # s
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
    # Physics engines, step h = 1e-4 s (measured: permanent sliding 1.1e-5 m bullet, 2.2e-5 m ode,
    # NRMSE 3.1e-4 / 2.5e-4, peak-to-peak 6e-5 / 1.7e-4, heat 5.8e-4 / 5.1e-4, events 0.20 / 0.18 ms).
    # The friction drops from mu_s to mu_k when a slip starts; a start one step off changes the
    # sliding velocity by (mu_s - mu_k) g h = 1e-4 m/s for the rest of the slip (about 0.3 s): 3e-5 m
    # per slip, 3e-4 m over the 9 slips at worst, 0.5 % of the 61.7 mm peak-to-peak.
    bullet: &rigid_physics
      permanent_sliding_abs: 3.0e-4       # m
      nrmse_sliding_disp: 5.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 5.0e-3    # 1
      energy_friction_rel: 5.0e-3         # 1: mu_k N times the path slid, as uncertain as the sliding
      # s: a transition lands on the 1e-4 s step and is seen at the end of the step after it
      # (2 steps, measured up to 0.23 ms); 5 steps leave room for a slow crossing of the yield level,
      # far below the 20 ms of the coefficient switched a step late (fixed, docs/engines.md).
      event_shift_max: 5.0e-4
      events_unmatched: 0   # count: every slip start and end is found, none extra
    ode: *rigid_physics
    # mujoco: the same figures as ode to three digits (permanent sliding 2.2e-5 m, events 0.18 ms).
    mujoco: *rigid_physics
    # dart at its default step, 2e-4 s (twice the others'; engines.dart.step): measured
    # peak-to-peak 2.1e-4, permanent 5.4e-5 m, events within 0.36 ms, all 18 matched;
    # the shared bounds, events within three of its steps.
    dart:
      permanent_sliding_abs: 3.0e-4       # m
      nrmse_sliding_disp: 5.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 5.0e-3    # 1
      energy_friction_rel: 5.0e-3         # 1: mu_k N times the path slid, as uncertain as the sliding
      event_shift_max: 6.0e-4             # s: three of dart's 2e-4 s steps (a transition seen up to 2.5 steps late)
      events_unmatched: 0   # count: every slip start and end is found, none extra
    # simbody: permanent sliding 1.1e-5 m, peak-to-peak 6.2e-5 (as bullet's), NRMSE 3.1e-4, heat
    # 5.8e-4, events within 0.196 ms: held to the issue's two steps (2e-4 s) instead of five.
    simbody:
      permanent_sliding_abs: 3.0e-4       # m
      nrmse_sliding_disp: 5.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 5.0e-3    # 1
      energy_friction_rel: 5.0e-3         # 1
      event_shift_max: 2.0e-4             # s, two steps: a transition seen at the end of the step after it
      events_unmatched: 0                 # count
