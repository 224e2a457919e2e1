# Tests for measure are added here.
