-- What a script sees of the host: the dangerous parts of Lua are not there.

for _, name in ipairs { "io", "debug", "package", "dofile", "loadfile" } do
  assert(_G[name] == nil, name .. " is reachable")
end
assert(type(os) == "table" and type(os.clock) == "function", "os.clock is missing")
for k in pairs(os) do assert(k == "clock", "os." .. k .. " is reachable") end
assert(string.dump == nil, "string.dump is reachable")
assert(getmetatable("") == "locked", "the string metatable is not locked")

-- load takes text only
local f = load("return 1 + 1")
assert(f and f() == 2, "load of text fails")
local ok, msg = pcall(load, "\27Lua", "=x", "b")
assert(not ok and msg:find("only text chunks"), "binary mode accepted: " .. tostring(msg))
local g, err = load("\27LuaT\0")
assert(g == nil and err:find("binary chunk"), "binary chunk loaded: " .. tostring(err))
-- an env argument still works
local h = load("return x", "=h", "t", { x = 5 })
assert(h() == 5, "load with env")

-- collectgarbage keeps only harmless options
assert(type(collectgarbage("count")) == "number")
for _, opt in ipairs { "stop", "restart", "incremental", "generational", "setpause" } do
  assert(not pcall(collectgarbage, opt), "collectgarbage('" .. opt .. "') allowed")
end

-- require finds modules on the search path only
assert(type(require "nurnie") == "table")
assert(require "nurnie.params" == require "nurnie.params", "modules are not cached")
for _, bad in ipairs { "../etc/passwd", "/etc/passwd", "nurnie..params", ".hidden", "a/b", "nurnie.params." } do
  local ok2, e = pcall(require, bad)
  assert(not ok2 and e:find("not allowed"), "require '" .. bad .. "': " .. tostring(e))
end
local ok3, e3 = pcall(require, "no.such.module")
assert(not ok3 and e3:find("not found"), tostring(e3))

-- math.random draws from the job's stream; reseeding is refused
local x = math.random()
assert(x >= 0 and x < 1)
assert(math.random(6) >= 1 and math.random(6) <= 6)
assert(not pcall(math.randomseed, 1), "math.randomseed allowed")
print("sandbox: ok")
