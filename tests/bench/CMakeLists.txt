# Benchmarks (Google Benchmark); figures go in the README.
