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
excitation: {kind: sine, frequency: 2.0, amplitude: 2.0, duration: 4.0, ramp: 0.5, tail: 0.5}   # Hz, m/s2, s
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
    # Physics engines: a contact that is compliant or regularised creeps a little while it sticks;
    # 0.1 mm (1e-4 m) of creep is invisible at the scale of a sliding test. Base acceleration: 5 %
    # of the 4 m/s2 range of the table's, 0.2 m/s2 RMS, allows contact chatter.
    bullet: {rms_sliding_disp: 1.0e-4, permanent_sliding_abs: 1.0e-4, rms_base_acc: 0.2}
    ode:    {rms_sliding_disp: 1.0e-4, permanent_sliding_abs: 1.0e-4, rms_base_acc: 0.2}
