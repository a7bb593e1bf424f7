# Agreement suite: a rigid block that never slides (peak table acceleration 2 m/s2 below the
# yield acceleration mu_s g = 4.90 m/s2). Every formulation reduces to the same block, so the base
# moves with the table and sliding_disp is 0 for all of them.
name: agreement_rigid_stick
description: rigid block, 2 m/s2 sine below the 4.90 m/s2 yield level, never slides
body:
  kind: rigid
  base: {mass: 50.0, size: [0.60, 0.50, 0.10]}     # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.5, kinetic: 0.5}   # yield 0.5 g = 4.90 m/s2
excitation: {kind: sine, frequency: 2.0, amplitude: 2.0, duration: 2.5, ramp: 0.5, tail: 0.5}   # Hz, m/s2, s
simulation: {output_dt: 0.002}   # s
compare:
  reference: coupled
  zoom_start: 1.0   # s
  zoom_end: 2.0     # s
  tolerances:
    # Native formulations: a rigid body makes newmark, decoupled and coupled the same exact piecewise
    # solution, so they agree to rounding. 1e-9 m and 1e-9 m/s2 are far above double rounding
    # (1e-16 relative) and far below anything physical.
    newmark:   {rms_sliding_disp: 1.0e-9, permanent_sliding_abs: 1.0e-9, rms_base_acc: 1.0e-9, events_unmatched: 0}
    decoupled: {rms_sliding_disp: 1.0e-9, permanent_sliding_abs: 1.0e-9, rms_base_acc: 1.0e-9, events_unmatched: 0}
    # Physics engines (measured: sliding 1e-20 m bullet, 7e-13 m ode; base acceleration 7e-6 m/s2 RMS
    # both). Their contact is a constraint: 1e-7 m (0.1 um) is the issue's bound for ODE's compliant
    # contact (docs/engines.md: 4.1e-11 m on a sticking block). The base acceleration, differenced over
    # a step of the table's motion, is at most half a step off: A w h / (2 sqrt 2) = 8.9e-4 m/s2 RMS
    # for 2 m/s2 at 2 Hz, hence 1e-3 m/s2.
    bullet: &rigid_physics
      rms_sliding_disp: 1.0e-7        # m
      permanent_sliding_abs: 1.0e-7   # m
      rms_base_acc: 1.0e-3            # m/s2
    ode: *rigid_physics
    # mujoco: sliding 3e-21 m, base acceleration NRMSE 1.7e-6: the same bounds.
    mujoco: *rigid_physics
    # dart at its default step, 2e-4 s (twice the others'; engines.dart.step): measured
    # sliding 1.9e-18 m; the shared bounds.
    dart:
      rms_sliding_disp: 1.0e-7        # m
      permanent_sliding_abs: 1.0e-7   # m
      rms_base_acc: 1.0e-3            # m/s2
    # simbody: sliding 5.6e-28 m, base acceleration NRMSE 1.7e-6: the same bounds.
    simbody: *rigid_physics
