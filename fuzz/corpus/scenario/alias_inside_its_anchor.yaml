# Agreement suite: a rigid block on a 10 degree slope that may slide downslope only (the slope
# convention of Newmark analyses). Yield acceleration g (mu_s cos 10 degree slope that may slide downslope only (the slope
# convention of Newmark analyses). Yield acceleration g (mu_s cos - sin) = 2.16 m/s2 downslope;
# the block ratchets downslope, one step per cycle, while the table accelerates upslope.
name: agreement_incline_downslope
description: rigid block on a 10 degree slope, downslope-only sliding, 1.4 Hz sine of 3 m/s2
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  incline_deg: 10.0
  sliding: downslope-only
  friction: {law: coulomb, static: 0.4, kinetic: 0.4}   # yield g (0.4 cos 10 - sin 10) = 2.16 m/s2
excitation: {kind: sine, frequency: 1.4, amplitude: 3.0, duration: 4.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 2.0   # s, a cycle at full amplitude (between the ramps)
  zoom_end: 3.1     # s
  tolerances:
    # Native formulations on a rigid body: the same exact block solution (see rigid_stick_slip.yaml);
    # gravity along the plane enters each the same way.
    newmark: &rigid_native
      nrmse_sliding_disp: 1.0e-6
      permanent_sliding_abs: 1.0e-6
      sliding_peak_to_peak_rel: 1.0e-6
      rms_base_acc: 1.0e-3
      epled: *rigid_native
    # No bullet or ode tolerances: a two-way contact cannot forbid upslope sliding, so both engines
    # refuse this case (Engine::CannotRun, docs/engines.md) and the report lists them as skipped with
    # that reason. Their creep on a slope with two-way sliding is measured in docs/engines.md.
