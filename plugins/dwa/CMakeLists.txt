# Plugin: dwa
