# Tests for cli are added here.
