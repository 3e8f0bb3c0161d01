# validation/reportlib: the pieces of validation/report (one job per module): stats (standard errors
# from the autocorrelation time), runs (the campaign's layout and each run's window numbers), maps
# (measures taken from maps.h5 and the bridge histogram), claims (the paper's claims and their
# verdicts), figures (the paper's figures through scripts/plot), document (REPORT.md).
