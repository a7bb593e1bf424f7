# engine_table_test's one case: a 1 kg rigid block, mu 0.33 (yield 3.236 m/s2), 1.4 Hz sine of
# 4.64 m/s2 for 1.5 s: it sticks and slips, so every engine has slip events to match.
name: engine_table_rigid_stick_slip_short
description: rigid block 1 kg, mu 0.33, 1.4 Hz sine of 4.64 m/s2, 1.5 s
body:
  kind: rigid
  base: {mass: 1.0, size: [0.1, 0.1, 0.05]}   # kg; m
interface:
  condition: free
  friction: {law: coulomb, static: 0.33, kinetic: 0.33}
excitation: {kind: sine, frequency: 1.4, amplitude: 4.64, duration: 1.5, ramp: 0.0}   # Hz, m/s2, s
simulation: {output_dt: 0.001}   # s
