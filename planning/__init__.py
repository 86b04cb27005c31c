"""Reduced-order and path planning: the 3D-LIP (``lip``), path planners (``paths``), overhead
images and obstacle detection (``perception``) and walking guidance (``navigation``); the
modules at this level are command lines."""
