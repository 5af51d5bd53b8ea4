end_time_s: 1
