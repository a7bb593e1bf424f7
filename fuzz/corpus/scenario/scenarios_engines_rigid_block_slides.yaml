# A 1 kg rigid block on a horizontal table, mu 0.33 (yield 3.236 m/s2), driven past its yield by a
# 1.4 Hz sine of 4.64 m/s2 peak: the physics engines' Coulomb sliding against the native solution (issues 3, 4).
name: rigid_block_slides
description: rigid block 1 kg, mu 0.33, 1.4 Hz sine of 4.64 m/s2, no ramp, 5 s
body:
  kind: rigid
  base: {mass: 1.0, size: [0.1, 0.1, 0.05]}   # kg; m along x, y, z
interface:
  condition: free
  friction: {law: coulomb, static: 0.33, kinetic: 0.33}
excitation:
  kind: sine
  frequency: 1.4     # Hz
  amplitude: 4.64    # m/s2
  duration: 5.0      # s
  ramp: 0.0          # s
simulation:
  output_dt: 0.001   # s
