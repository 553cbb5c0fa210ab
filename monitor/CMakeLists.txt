# grf-monitor: issue 3
