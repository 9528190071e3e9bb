"""The analyses: operating point, balance, equilibria, linearization, Hopf, cycles, transients, sweeps."""
