# Agreement suite: the study's flexible body (reconstructed, scenarios/botero_romo_free.yaml) free
# to slide, 4 s of its 1.4 Hz, 4.5 m/s2 sine. The coupled formulation is the reference; decoupled
# and newmark leave out the coupling of body and sliding by construction, so their sliding and
# accelerations are reported, not judged. One thing physics fixes: until the first slip the base
# sticks, so decoupled (fixed-base response, then the block) and coupled solve the same problem and
# must find the same first slip. The physics engines model the same coupled physics and are judged.
name: agreement_flexible_free
description: study body, free to slide (yield 3.2 m/s2), 1.4 Hz sine of 4.5 m/s2 for 4 s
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
  condition: free
  friction: {law: coulomb, static: 0.326, kinetic: 0.326}   # yield 0.326 g = 3.2 m/s2
excitation: {kind: sine, frequency: 1.4, amplitude: 4.5, duration: 4.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.001}   # s, resolves the 31.8 Hz second mode
compare:
  reference: coupled
  # 50 Hz: above the first two modes (4.85 and 31.8 Hz), below a time-stepped contact's chatter.
  lowpass_hz: 50.0
  zoom_start: 2.0   # s, a cycle at full amplitude (between the ramps)
  zoom_end: 3.1     # s
  tolerances:
    # Same fixed-base problem up to the first slip, events located to the solver's 1e-9 relative
    # tolerance: 1e-6 s is far above that. (newmark's rigid body slips later: it has no
    # dynamic amplification, so nothing is judged for it.)
    decoupled: {first_slip_shift: 1.0e-6}
    # Physics engines, step h = 1e-4 s (measured, bullet and ode alike: sliding NRMSE 7.2e-5,
    # peak-to-peak 3.9e-5 of 33.7 mm, base NRMSE 8.0e-5, plate NRMSE 4.5e-4, heat 2.2e-5, events
    # 0.20 ms bullet and 0.18 ms ode). Semi-implicit Euler puts the second mode (31.8 Hz, w h = 0.02)
    # off by (w h)^2 / 24 = 1.7e-5 in frequency, a phase drift of 0.017 rad over its 160 cycles here,
    # and the differenced accelerations are half a step late (1.6e-4 of the range): 5e-3 on the
    # plates (low-passed at 50 Hz as for the native engines) and 1e-3 on the base keep 30 times below
    # what decoupled and newmark miss by leaving the coupling out (0.15 and 0.05). Sliding: each
    # transition one step off (1/2 da h^2, 2.5e-8 m) and the plates' phase error in the base shear:
    # 1e-3 of the range and of the heat (mu N times the path slid).
    bullet: &flexible_physics
      nrmse_sliding_disp: 1.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 1.0e-3    # 1
      nrmse_base_acc: 1.0e-3              # 1, of the base acceleration's range
      nrmse_plate_acc: 5.0e-3             # 1, of each plate's acceleration range
      energy_friction_rel: 1.0e-3         # 1
      # s: a transition lands on the 1e-4 s step and is seen at the end of the step after it
      # (2 steps, measured up to 0.23 ms); 5 steps leave room for a slow crossing of the yield level,
      # far below the 20 ms of the coefficient switched a step late (fixed, docs/engines.md).
      event_shift_max: 5.0e-4
      events_unmatched: 0   # count: every slip start and end is found, none extra
    ode: *flexible_physics
    # mujoco (step 1e-4 s, joint dry friction): measured sliding NRMSE 7.7e-5, peak-to-peak 1.5e-4,
    # base NRMSE 8.3e-5, plate NRMSE 4.4e-4, heat 1.5e-4, events within 0.20 ms, all matched.
    mujoco: *flexible_physics
    # dart (its default step 2e-4 s, boxed-LCP contact, Dantzig): measured peak-to-peak 7.6e-5, plate
    # acceleration NRMSE 9.7e-4, all 18 events within 0.37 ms: mujoco's bounds.
    dart: *flexible_physics
    # simbody (step 1e-4 s): the same figures as ode to two digits (sliding NRMSE 7.2e-5,
    # peak-to-peak 3.9e-5, base NRMSE 8.0e-5, plate NRMSE 4.5e-4, heat 2.2e-5), events within
    # 0.196 ms: held to the issue's two steps (2e-4 s) instead of five.
    simbody:
      nrmse_sliding_disp: 1.0e-3          # 1, of the sliding range
      sliding_peak_to_peak_rel: 1.0e-3    # 1
      nrmse_base_acc: 1.0e-3              # 1, of the base acceleration's range
      nrmse_plate_acc: 5.0e-3             # 1, of each plate's acceleration range
      energy_friction_rel: 1.0e-3         # 1
      event_shift_max: 2.0e-4             # s, two steps: a transition seen at the end of the step after it
      events_unmatched: 0                 # count
