"""Theory: every exact or reference value the report compares against."""
