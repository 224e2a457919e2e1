# Tests for scene are added here.
