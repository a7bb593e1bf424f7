description: SYNTHETIC recording of botero_romo_free (coupled model, mu_s 0.36, mu_k 0.3, damping 0.03), 200 Hz, seeded noise (seed 20261212), responses 12 ms late
synthetic: true
rename: {LVDT: sliding_disp}
units: {sliding_disp: mm}
csv_hash: 9bb6e24ced5de0b3   # ties this sidecar to its CSV
