# Agreement suite: the study's flexible body (reconstructed, scenarios/botero_romo_fixed.yaml)
# bolted to the table, 4 s of its 1.4 Hz, 4.5 m/s2 sine. With the base fixed, the decoupled
# formulation's first step is the coupled one's whole problem: plate accelerations must be identical.
# newmark takes the body as rigid (every plate moves with the base): reported, not judged.
name: agreement_flexible_fixed
description: study body, fixed base, 1.4 Hz sine of 4.5 m/s2 for 4 s
body:
  kind: lumped
  base: {mass: 40.0, size: [0.60, 0.50, 0.08]}     # kg; m (the reference study's reconstructed body)
  plates:                                          # bottom to top; height: centre above base top, m
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.25}
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.50}
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.75}
  rods: {count: 2, diameter: 0.014, youngs_modulus: 200.0e9, spacing: 0.20}   # m, Pa, m
  stiffness: cantilever
  damping: {kind: rayleigh, ratio: 0.02}           # on modes 1 and 2
interface:
  condition: fixed
excitation: {kind: sine, frequency: 1.4, amplitude: 4.5, duration: 4.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.001}   # s, resolves the 31.8 Hz second mode
compare:
  reference: coupled
  zoom_start: 2.0   # s, a cycle at full amplitude (between the ramps)
  zoom_end: 3.1     # s
  tolerances:
    # The same fixed-base solution: agreement to rounding. 1e-9 m/s2 RMS against accelerations of
    # a few m/s2 is a relative 1e-9, well above double rounding; sliding is 0 for both.
    decoupled:
      rms_base_acc: 1.0e-9
      rms_plate_acc: 1.0e-9
      rms_sliding_disp: 0.0
    # Physics engines, step h = 1e-4 s (measured: plate NRMSE 1.9e-5 bullet, 1.8e-5 ode; base NRMSE
    # 2.8e-4 / 3.6e-4; sliding 1.8e-21 m / 6.6e-8 m RMS). An acceleration differenced over the step
    # that starts at a row is half a step late: h w / (4 sqrt 2) = 1.6e-4 of the range for the sine,
    # more in the ramps, hence 1e-3 of the range for base and plates; that is 35 times below newmark's
    # rigid plates (0.035), the smallest physical difference in this file. ODE's weld is a joint with
    # CFM: it gives by 1.3e-7 m (docs/engines.md), hence 1e-6 m of sliding; Bullet's motor weld, 0.
    bullet: &flexible_physics
      nrmse_plate_acc: 1.0e-3     # 1, of each plate's acceleration range
      nrmse_base_acc: 1.0e-3      # 1, of the base acceleration's range
      rms_sliding_disp: 1.0e-6    # m
    ode: *flexible_physics
    # mujoco (step 1e-4 s, weld: the base joint's dry friction with a 1e9 N limit): measured plate
    # NRMSE 1.9e-5, base NRMSE 2.8e-4, sliding 9.6e-10 m RMS: within the same bounds.
    mujoco: *flexible_physics
    # dart (its default step 2e-4 s, weld: the contact's friction with coefficient 1000): measured
    # plate NRMSE 4.1e-5, sliding 2.2e-16 m: within the same bounds.
    dart: *flexible_physics
    # simbody (weld: the base held at the table's velocity every step): plate NRMSE 1.9e-5, base
    # NRMSE 2.8e-4, sliding 4e-25 m: the same bounds.
    simbody: *flexible_physics
