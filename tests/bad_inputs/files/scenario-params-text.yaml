speed_mps: 40
end_time_s: 0.01
parameters: params-text.yaml
model: reference
