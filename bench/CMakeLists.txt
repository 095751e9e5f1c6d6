# Benchmarks (docs in bench/README.md). Each bench/*.cpp is one executable.
