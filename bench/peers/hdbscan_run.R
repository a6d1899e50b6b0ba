#!/usr/bin/env Rscript
# HDBSCAN (Campello, Moulavi & Sander 2013) from R's dbscan package on the CSV files of bench/peers/hdbscan_data.py:
#   Rscript bench/peers/hdbscan_run.R MINPTS OUT_DIR FILE.csv...
# writes OUT_DIR/<name>.hdbscan (one label per line; 0 = noise, as dbscan::hdbscan returns it).
args <- commandArgs(trailingOnly = TRUE)
min_pts <- as.integer(args[1])
out <- args[2]
suppressPackageStartupMessages(library(dbscan))
for (file in args[-(1:2)]) {
  x <- as.matrix(read.csv(file))
  fit <- dbscan::hdbscan(x, minPts = min_pts)
  name <- sub("\\.csv$", "", basename(file))
  writeLines(as.character(fit$cluster), file.path(out, paste0(name, ".hdbscan")))
}
cat(sprintf("hdbscan_run.R: dbscan %s, R %s, minPts = %d, %d files\n", as.character(packageVersion("dbscan")),
            getRversion(), min_pts, length(args) - 2), file = stderr())
