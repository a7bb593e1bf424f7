# Agreement suite: a recorded motion. The first 21 s (to the 95 % point of its Arias intensity) of
# Cape Mendocino 1992, Petrolia, 0 degrees (PGA 0.59 g), read from the project's records
# (data/records, public domain, from SLAMMER's bundle; dt 0.02 s from its index.csv), drive a rigid
# block with a yield acceleration of 0.2 g.
name: agreement_recorded_motion_petrolia
description: rigid block, yield 0.2 g, CapeMendocino1992 PET-000 (first 21 s), two-way sliding
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.2, kinetic: 0.2}   # yield 0.2 g = 1.96 m/s2
excitation:
  kind: record
  file: ../../data/records/CapeMendocino1992_PET-000   # relative to this file's folder
  format: column
  units: g
  dt: 0.02          # s, from data/records/index.csv
  duration: 21.0    # s, the strong part (every slip of more than a few mm is in it)
  tail: 1.0         # s of rest so that the block stops
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 3.0   # s, the strong pulse
  zoom_end: 6.0   # s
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
    # Physics engines, step h = 1e-4 s, with the tolerances of recorded_motion.yaml (their reasons are
    # there). Measured here: permanent sliding 2.1e-6 m of 38.2 mm, NRMSE 3.2e-5, peak-to-peak 8e-8,
    # heat 3.0e-5, events within 0.24 ms; bullet and ode alike but for one slip.
    ode: &rigid_physics
      permanent_sliding_abs: 5.0e-4       # m
      nrmse_sliding_disp: 2.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 2.0e-3    # 1
      energy_friction_rel: 2.0e-3         # 1: mu N times the path slid
      # s: a transition lands on the 1e-4 s step and is seen at the end of the step after it
      # (2 steps, measured up to 0.23 ms); 5 steps leave room for a slow crossing of the yield level,
      # far below the 20 ms of the coefficient switched a step late (fixed, docs/engines.md).
      event_shift_max: 5.0e-4
      events_unmatched: 0   # count: every slip start and end is found, none extra
    # Bullet misses one slip: 4.23996 to 4.24005 s, 89 us long, shorter than its 100 us step (its
    # slide is below 1e-9 m); ODE's contact happens to catch it. A slip shorter than the step cannot
    # be asked of a stepping engine, so that start and end (2 events) are allowed, no more.
    bullet:
      permanent_sliding_abs: 5.0e-4       # m
      nrmse_sliding_disp: 2.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 2.0e-3    # 1
      energy_friction_rel: 2.0e-3         # 1
      event_shift_max: 5.0e-4             # s
      events_unmatched: 2                 # count: the 89 us slip above
    # mujoco catches the short slip as ode does (all events matched, within 0.24 ms): ode's bounds.
    mujoco: *rigid_physics
    # dart at its default step, 2e-4 s (twice the others'; engines.dart.step) misses the 89 us slip, as
    # bullet does at 1e-4 s (at 1e-4 s dart catches it); otherwise peak-to-peak 8.4e-7, events within
    # 0.44 ms: bullet's bounds, events within three of its steps.
    dart:
      permanent_sliding_abs: 5.0e-4       # m
      nrmse_sliding_disp: 2.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 2.0e-3    # 1
      energy_friction_rel: 2.0e-3         # 1
      event_shift_max: 6.0e-4             # s: three of dart's 2e-4 s steps
      events_unmatched: 2                 # count: the 89 us slip above
    # simbody misses the 89 us slip, as bullet does (its exact velocity-level Coulomb row holds
    # the base over that step); otherwise ode's figures (NRMSE 3.2e-5, peak-to-peak 8.2e-8, events
    # within 0.24 ms): bullet's bounds.
    simbody:
      permanent_sliding_abs: 5.0e-4       # m
      nrmse_sliding_disp: 2.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 2.0e-3    # 1
      energy_friction_rel: 2.0e-3         # 1
      event_shift_max: 5.0e-4             # s
      events_unmatched: 2                 # count: the 89 us slip above
