# Tests for prep are added here.
