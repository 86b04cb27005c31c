"""Reduced-order and path planning: 3D-LIP walking patterns, APF and A* planners."""
