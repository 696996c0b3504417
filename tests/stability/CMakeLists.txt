# tests/stability
