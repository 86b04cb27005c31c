"""The project's own full-order Cassie model: URDF, builder, kinematics and standing pose."""
