"""Overhead images of a scene: generated or rendered images, their pixel calibration and the
detection of circular obstacles in them."""
