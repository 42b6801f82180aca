# Writes data/us-counties.curves: the county map of the contiguous United States from the R
# package maps (database "county", GPL-2; Debian: r-cran-maps), every polygon as one closed ring
# of segments, lon/lat degrees, a comment line naming its county before it. Shared borders stay
# shared exactly: both neighbours' rings print the same stored single-precision numbers as the
# same 9-digit decimals, so they read back as the same doubles. Rings keep the data's own
# orientation (mostly clockwise) and its flaws (a few overlaps between neighbours).
#
#   apt-get install r-base-core r-cran-maps
#   Rscript scripts/us_counties.R data/us-counties.curves
library(maps)
m <- map("county", plot = FALSE, fill = TRUE)
out <- file(commandArgs(TRUE)[1], "w")
cat("# US counties: R package maps 3.4, database \"county\" (GPL-2), written by scripts/us_counties.R\n", file = out)
cat("# one closed ring of segments per polygon, lon/lat degrees; see data/SOURCES.md\n", file = out)
x <- m$x
y <- m$y
n <- length(x)
start <- 1
ring <- 0
for (i in seq_len(n + 1)) {
  if (i > n || is.na(x[i])) {
    k <- i - 1
    ring <- ring + 1
    xs <- x[start:k]
    ys <- y[start:k]
    # The data closes some rings by repeating the first point: that point once.
    while (length(xs) > 1 && xs[length(xs)] == xs[1] && ys[length(ys)] == ys[1]) {
      xs <- xs[-length(xs)]
      ys <- ys[-length(ys)]
    }
    if (length(xs) >= 3) {
      cat(sprintf("# %s\n", m$names[ring]), file = out)
      nx <- c(xs[-1], xs[1])
      ny <- c(ys[-1], ys[1])
      cat(sprintf("S %.9g %.9g %.9g %.9g\n", xs, ys, nx, ny), sep = "", file = out)
    }
    start <- i + 1
  }
}
close(out)
