# An example base scenario for `slidelab batch --scenario` (data/examples/manifest.csv): a 10 m slope
# as one mode (shear-wave velocity 300 m/s, 5 % damping) on a 5 degree incline, sliding downslope
# only. Each manifest row replaces the excitation with its record and sets the friction from its ky_g.
name: example_slope
description: modal slope, 10 m, Vs 300 m/s, 5 degrees, downslope-only (a batch base scenario)
body: {kind: modal, height: 10, shear_wave_velocity: 300, damping: {ratio: 0.05}}
interface: {condition: free, incline_deg: 5, sliding: downslope-only, yield_acceleration_g: 0.1}
excitation:                 # replaced by each row's record; here so that `slidelab run` can try the file
  kind: record
  file: ../records/CapeMendocino1992_PET-000   # relative to this file's folder
  format: column
  units: g
  dt: 0.02                  # s, from data/records/index.csv
  scale: -1                 # SLAMMER's rigid-block convention: positive values slide downslope (docs/physics.md, Signs)
  tail: 5                   # s of rest
simulation: {output_dt: 0.02}
