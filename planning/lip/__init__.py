"""3D linear-inverted-pendulum (3D-LIP) walking-pattern generator (paper section 3).

Straight walking, turning and stairs from a step-parameter table; see
:func:`planning.lip.pattern.generate_plan` and :class:`planning.lip.plan.LipPlan`.
"""
