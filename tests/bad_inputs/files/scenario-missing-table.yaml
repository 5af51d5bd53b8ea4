speed_mps: 40
end_time_s: 0.01
table: /nonexistent/table.dat
model: reference
