# Tests for engines are added here.
