# Agreement suite: a recorded motion. The first 8 s of Northridge 1994, Rinaldi Receiving Station,
# 228 degrees (PGA 0.825 g), read from the project's records (data/records, public domain, from
# SLAMMER's bundle; dt 0.01 s from its index.csv), drive a rigid block with a yield acceleration of
# 0.2 g.
name: agreement_recorded_motion
description: rigid block, yield 0.2 g, Northridge 1994 RRS-228 (first 8 s), two-way sliding
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.2, kinetic: 0.2}   # yield 0.2 g = 1.96 m/s2
excitation:
  kind: record
  file: ../../data/records/Northridge1994_RRS-228   # relative to this file's folder
  format: column
  units: g
  dt: 0.01          # s, from data/records/index.csv
  duration: 8.0     # s, the strong part (every slip of more than a few mm is in it)
  tail: 1.0         # s of rest so that the block stops
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 2.0   # s, the strong pulse
  zoom_end: 4.0     # s
  tolerances:
    # Native formulations on a rigid body: the same exact block solution under the same piecewise
    # linear record (see rigid_stick_slip.yaml).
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
    # Physics engines, step h = 1e-4 s (measured: permanent sliding 6.6e-5 m of 219.6 mm, NRMSE 1.2e-4,
    # peak-to-peak 1.5e-4, heat 9.4e-5, events 0.22 ms; bullet and ode alike). Most slips end in a
    # stick, which wipes out the velocity error; the five that reverse at once leave up to
    # mu g h = 2e-4 m/s each until the next stick (under 0.5 s): 1e-4 m each, 5e-4 m in all, 1.2e-3 of
    # the 433 mm range and 7e-4 of the 0.72 m path that makes the heat, hence 2e-3.
    bullet: &rigid_physics
      permanent_sliding_abs: 5.0e-4       # m
      nrmse_sliding_disp: 2.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 2.0e-3    # 1
      energy_friction_rel: 2.0e-3         # 1: mu N times the path slid
      # s: a transition lands on the 1e-4 s step and is seen at the end of the step after it
      # (2 steps, measured up to 0.23 ms); 5 steps leave room for a slow crossing of the yield level,
      # far below the 20 ms of the coefficient switched a step late (fixed, docs/engines.md).
      event_shift_max: 5.0e-4
      events_unmatched: 0   # count: every slip start and end is found, none extra
    ode: *rigid_physics
    # mujoco: the same figures as ode to three digits (both semi-implicit Euler with a hard stick).
    mujoco: *rigid_physics
    # dart at its default step, 2e-4 s (twice the others'; engines.dart.step): measured
    # peak-to-peak 1.6e-4, events within 0.46 ms, all 42 matched;
    # the shared bounds, events within three of its steps.
    dart:
      permanent_sliding_abs: 5.0e-4       # m
      nrmse_sliding_disp: 2.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 2.0e-3    # 1
      energy_friction_rel: 2.0e-3         # 1: mu N times the path slid
      event_shift_max: 6.0e-4             # s: three of dart's 2e-4 s steps (a transition seen up to 2.5 steps late)
      events_unmatched: 0   # count: every slip start and end is found, none extra
    # simbody: the same figures as ode to two digits (events 0.22 ms, all matched). Those events are 2.2 to
    # 2.4 steps late, as ode's and mujoco's: the issue's two steps are not met, the shared 5-step
    # bound (above) is kept.
    simbody: *rigid_physics
