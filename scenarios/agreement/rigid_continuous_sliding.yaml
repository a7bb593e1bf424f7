# Agreement suite: continuous sliding. The yield acceleration (mu g = 0.49 m/s2) is a tenth of the
# table's peak (5 m/s2): between the ramps (1 to 4 s) the block never sticks for a finite time; each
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
excitation: {kind: sine, frequency: 2.0, amplitude: 5.0, duration: 5.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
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
    # Physics engines: the block slides at up to 0.4 m/s, so a step-smeared reversal costs about
    # 0.4 mm of a ~0.2 m peak-to-peak; 5 % on sliding, events within 10 ms, 5 % of the heat.
    bullet: &rigid_physics
      nrmse_sliding_disp: 0.05
      sliding_peak_to_peak_rel: 0.05
      event_shift_max: 0.01
      energy_friction_rel: 0.05
    ode: *rigid_physics
