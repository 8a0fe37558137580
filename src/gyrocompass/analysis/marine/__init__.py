"""The engineering of a marine gyrocompass: settling, Schuler tuning, speed-error tables,
rolling error, the nutation-averaged model's accuracy and the performance clauses of the
standards (IMO A.424/A.821, ISO 22090-1)."""
