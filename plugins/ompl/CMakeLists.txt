# Plugin: ompl
