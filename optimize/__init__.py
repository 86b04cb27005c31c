"""Full-order gait optimization of Cassie by direct collocation with constraint forces."""
