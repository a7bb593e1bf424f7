description: SYNTHETIC recording of botero_romo_fixed (coupled model, mu_s 0.36, mu_k 0.3, damping 0.03), 200 Hz, seeded noise (seed 20261212), responses 12 ms late
synthetic: true
csv_hash: e99ee50d9f3b43a5   # ties this sidecar to its CSV
