"""Helpers every layer may use: one-line command-line errors, JSON output, progress bars and
atomic file writes (:mod:`common.cli`)."""
