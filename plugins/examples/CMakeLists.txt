# Plugin: examples
