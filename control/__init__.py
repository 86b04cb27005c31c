"""Closed-loop walking: virtual-constraint controller and simulation of the compliant Cassie."""
