# Root package. Components live in sim/, perception/, planning/, learning/,
# experiments/, proto/, core/; cross-package tests in tests/.
exports_files(["README.md"])
