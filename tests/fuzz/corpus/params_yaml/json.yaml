{"planner": "teb_nlopt", "params": {"dt_ref": "0.3", "max_vel_x": 0.4}}
