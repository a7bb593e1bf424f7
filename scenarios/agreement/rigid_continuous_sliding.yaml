# Agreement suite: continuous sliding. The yield acceleration (mu g = 0.49 m/s2) is a tenth of the
# table's peak (5 m/s2): between the ramps (1 to 3 s) the block never sticks for a finite time; each
# time the sliding velocity passes zero the table's acceleration is far above the yield level and
# the slip reverses at once. (It sticks briefly in the ramps, where the table's motion is small.)
name: agreement_rigid_continuous_sliding
description: rigid block, 2 Hz sine of 5 m/s2 over a 0.49 m/s2 yield level, slides all the time
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.05, kinetic: 0.05}   # yield 0.05 g = 0.49 m/s2
excitation: {kind: sine, frequency: 2.0, amplitude: 5.0, duration: 4.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 2.0   # s
  zoom_end: 3.0     # s
  tolerances:
    # Native formulations on a rigid body: the same exact block solution (see rigid_stick_slip.yaml
    # for the reasoning behind each limit).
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
    # Physics engines, step h = 1e-4 s (measured: permanent sliding 1.3e-4 m of 12.7 mm, NRMSE 1.3e-3,
    # peak-to-peak 1.2e-3, heat 1.1e-4, events 0.23 ms; bullet and ode alike). The block reverses
    # without sticking, so the friction flips within a step: up to mu g h = 4.9e-5 m/s of sliding
    # velocity error per reversal, kept until the next (at most a half cycle, 0.25 s): 1.2e-5 m each,
    # 4e-4 m over the 32 transitions at worst; that is 0.6 % of the 65 mm range, hence 1 %, and 5e-4 of
    # the 0.75 m path that makes the heat, hence 1e-3.
    bullet: &rigid_physics
      permanent_sliding_abs: 4.0e-4       # m
      nrmse_sliding_disp: 0.01            # 1, of the sliding range
      sliding_peak_to_peak_rel: 0.01      # 1
      energy_friction_rel: 1.0e-3         # 1: mu N times the path slid
      # s: a transition lands on the 1e-4 s step and is seen at the end of the step after it
      # (2 steps, measured up to 0.23 ms); 5 steps leave room for a slow crossing of the yield level,
      # far below the 20 ms of the coefficient switched a step late (fixed, docs/engines.md).
      event_shift_max: 5.0e-4
      events_unmatched: 0   # count: every slip start and end is found, none extra
    ode: *rigid_physics
    # mujoco: the same figures as ode to three digits (both semi-implicit Euler with a hard stick).
    mujoco: *rigid_physics
    # dart at its default step, 2e-4 s (twice the others'; engines.dart.step): measured
    # peak-to-peak 2.6e-3, permanent 2.1e-4 m, events within 0.50 ms, all 32 matched;
    # the shared bounds, events within three of its steps.
    dart:
      permanent_sliding_abs: 4.0e-4       # m
      nrmse_sliding_disp: 0.01            # 1, of the sliding range
      sliding_peak_to_peak_rel: 0.01      # 1
      energy_friction_rel: 1.0e-3         # 1: mu N times the path slid
      event_shift_max: 6.0e-4             # s: three of dart's 2e-4 s steps (a transition seen up to 2.5 steps late)
      events_unmatched: 0   # count: every slip start and end is found, none extra
    # simbody: the same figures as ode to two digits (events 0.23 ms, all matched). Those events are 2.2 to
    # 2.4 steps late, as ode's and mujoco's: the issue's two steps are not met, the shared 5-step
    # bound (above) is kept.
    simbody: *rigid_physics
