"""The gait library itself: Bezier fits of gaits, the checksummed cache folder, interpolation
over speed, and the parallel, resumable build (the command-line modules of :mod:`gaitlib` run
it)."""
