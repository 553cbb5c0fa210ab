# grf-agent: issue 3
