# Agreement suite: the study's flexible body (reconstructed, scenarios/botero_romo_free.yaml) free
# to slide, 6 s of its 1.4 Hz, 4.5 m/s2 sine. The coupled formulation is the reference; decoupled
# and newmark leave out the coupling of body and sliding by construction, so their sliding and
# accelerations are reported, not judged. One thing physics fixes: until the first slip the base
# sticks, so decoupled (fixed-base response, then the block) and coupled solve the same problem and
# must find the same first slip. The physics engines model the same coupled physics and are judged.
name: agreement_flexible_free
description: study body, free to slide (yield 3.2 m/s2), 1.4 Hz sine of 4.5 m/s2 for 6 s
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
excitation: {kind: sine, frequency: 1.4, amplitude: 4.5, duration: 6.0, ramp: 1.0, tail: 1.0}   # Hz, m/s2, s
simulation: {output_dt: 0.001}   # s, resolves the 31.8 Hz second mode
compare:
  reference: coupled
  # 50 Hz: above the first two modes (4.85 and 31.8 Hz), below a time-stepped contact's chatter.
  lowpass_hz: 50.0
  zoom_start: 3.0   # s
  zoom_end: 4.1     # s
  tolerances:
    # Same fixed-base problem up to the first slip, events located to the solver's 1e-9 relative
    # tolerance: 1e-6 s is far above that. (newmark's rigid body slips later: it has no
    # dynamic amplification, so nothing is judged for it.)
    decoupled: {first_slip_shift: 1.0e-6}
    # Physics engines: the same coupled physics with a time-stepped contact and a discretised body;
    # 10 % on sliding and heat, plate accelerations within 15 % of their range (low-passed), slip
    # events within 20 ms.
    bullet: &flexible_physics
      nrmse_sliding_disp: 0.10
      sliding_peak_to_peak_rel: 0.10
      nrmse_base_acc: 0.15
      nrmse_plate_acc: 0.15
      event_shift_max: 0.02
      energy_friction_rel: 0.10
    ode: *flexible_physics
