# Agreement suite: a recorded motion. The first 12 s of Northridge 1994, Rinaldi Receiving Station,
# 228 degrees (PGA 0.825 g), read from the shared records (../shared/records, never copied into the
# project; dt 0.01 s from its index.csv), drive a rigid block with a yield acceleration of 0.2 g.
name: agreement_recorded_motion
description: rigid block, yield 0.2 g, Northridge 1994 RRS-228 (first 12 s), two-way sliding
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.2, kinetic: 0.2}   # yield 0.2 g = 1.96 m/s2
excitation:
  kind: record
  file: ../../../shared/records/Northridge1994_RRS-228   # relative to this file's folder
  format: column
  units: g
  dt: 0.01          # s, from ../shared/records/index.csv
  duration: 12.0    # s, the strong part
  tail: 2.0         # s of rest so that the block stops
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
    # Physics engines: a record has many short slips, each smeared by a step; 10 % on sliding and
    # heat, events within 10 ms.
    bullet: &rigid_physics
      nrmse_sliding_disp: 0.10
      sliding_peak_to_peak_rel: 0.10
      event_shift_max: 0.01
      energy_friction_rel: 0.10
    ode: *rigid_physics
