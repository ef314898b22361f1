"""The workflows the CLI runs: compare, reproduce, calibrate, sweep, bench, converge, ensemble."""
