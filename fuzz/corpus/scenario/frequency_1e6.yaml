name: block
body: {kind: rigid, base: {mass: 1.0, size: [0.1, 0.1, 0.05]}}
interface:
  condition: free
  friction: {law: coulomb, static: 0.3, kinetic: 0.3}
excitation: {kind: sine, frequency: 1e6, amplitude: 4.0, duration: 2.5}
