# The study's lumped-mass model (Botero and Romo, "Kinetic effect on flexible bodies behavior"),
# free to slide on the horizontal shaking table.
# RECONSTRUCTED: the paper gives no dimensions, masses or rod sizes. The values below are this
# project's reconstruction (see docs/reference-study.md): a 40 kg base, three steel plates of
# 4.44 kg on two 14 mm steel rods, and a friction coefficient that gives the reported yield
# acceleration of about 3.2 m/s2 (0.326 g).
name: botero_romo_free
description: Botero-Romo lumped model, free to slide, 1.4 Hz sine of 4.5 m/s2 (reconstructed body)
body:
  kind: lumped
  base: {mass: 40.0, size: [0.60, 0.50, 0.08]}     # kg; m along x (motion), y, z
  plates:                                          # bottom to top; height: centre above base top, m
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.25}
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.50}
    - {mass: 4.44, radius: 0.15, thickness: 0.008, height: 0.75}
  rods: {count: 2, diameter: 0.014, youngs_modulus: 200.0e9, spacing: 0.20}   # m, Pa, m (across the motion)
  stiffness: cantilever
  damping: {kind: rayleigh, ratio: 0.02}           # on modes 1 and 2
interface:
  condition: free
  incline_deg: 0.0
  sliding: two-way
  friction: {law: coulomb, static: 0.326, kinetic: 0.326}   # yield 0.326 g = 3.2 m/s2
excitation:
  kind: sine
  frequency: 1.4       # Hz
  amplitude: 4.5       # m/s2, peak table acceleration after the ramp
  duration: 32.0       # s
  ramp: 1.0            # s, half-cosine taper at both ends
  tail: 2.0            # s of rest after the motion
simulation:
  output_dt: 0.001     # s
