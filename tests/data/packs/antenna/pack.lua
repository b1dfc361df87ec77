-- A pack that adds a nurnie kind, in Lua alone: the antenna (antenna.lua), a
-- rule that puts antennas on cuboids, and a style that fills with them.
return {
  name = "antenna",
  version = "0.1.0",
  description = "Antennas: a nurnie kind, a rule that raises them on cuboids, and the relay style",
  engine = "0.1",
  kinds = { require "antenna.antenna" },
  rules = { require "antenna.rooftop" },
  styles = { "relay" },
}
