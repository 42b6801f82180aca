# Benchmarks arrive with the arrangement issue (side by side with CGAL in the same run).
