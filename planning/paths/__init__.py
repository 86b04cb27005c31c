"""Path planning on planar scenes of circular obstacles: the scene, APF, A*, Theta*, the
exact shortest path, margin plans and the planners' comparison."""
