# Plugin: teb
