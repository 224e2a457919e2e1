# Tests for render are added here.
