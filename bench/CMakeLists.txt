# Benchmark programs; figures go to bench/RESULTS.md.
