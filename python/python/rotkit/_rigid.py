class RigidTransform:
    """Placeholder."""
