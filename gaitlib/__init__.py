"""Gait library: build, cache, virtual-constraint fits and interpolation over speed."""
