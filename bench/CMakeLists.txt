# Benchmarks land with the performance issue; the folder keeps its place in the build.
