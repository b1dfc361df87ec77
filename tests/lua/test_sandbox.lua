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

-- Finalizers run with hooks off, where no limit could stop a loop: refused.
assert(not pcall(setmetatable, {}, { __gc = function() end }), "__gc accepted")
assert(not pcall(setmetatable, {}, { __gc = true }), "__gc = true accepted (it marks the table)")
local plain_mt = { __index = function(_, k) return k * 2 end }
local obj = setmetatable({}, plain_mt)
assert(getmetatable(obj) == plain_mt and obj[21] == 42, "setmetatable without __gc")
assert(setmetatable(obj, nil) == obj and getmetatable(obj) == nil, "setmetatable(t, nil)")

-- The library functions that loop in C are replaced (nn_lcost.c); they must
-- still do exactly what the manual says.
local function same(a, b)
  if #a ~= #b then return false end
  for i = 1, #a do if a[i] ~= b[i] then return false end end
  return true
end
local t = { "a", "b", "c" }
table.insert(t, "d")
assert(same(t, { "a", "b", "c", "d" }), "insert at the end")
table.insert(t, 1, "z")
assert(same(t, { "z", "a", "b", "c", "d" }), "insert at the front")
table.insert(t, 6, "e")
assert(same(t, { "z", "a", "b", "c", "d", "e" }), "insert at #t + 1")
assert(not pcall(table.insert, t, 8, "x"), "insert beyond #t + 1")
assert(not pcall(table.insert, t, 0, "x"), "insert at 0")
assert(not pcall(table.insert, t, 1, 2, 3), "insert with 4 arguments")
assert(not pcall(table.insert, nil, 1), "insert into nil")
assert(table.remove(t) == "e" and table.remove(t, 1) == "z", "remove last, first")
assert(same(t, { "a", "b", "c", "d" }), "after remove")
assert(table.remove(t, 5) == nil and #t == 4, "remove at #t + 1")
assert(not pcall(table.remove, t, 7), "remove beyond #t + 1")
local empty = {}
assert(table.remove(empty) == nil and table.remove(empty, 0) == nil, "remove from an empty list")
assert(same(table.move({ 1, 2, 3, 4, 5 }, 2, 4, 1), { 2, 3, 4, 4, 5 }), "move down, overlapping")
assert(same(table.move({ 1, 2, 3, 4, 5 }, 1, 3, 3), { 1, 2, 1, 2, 3 }), "move up, overlapping")
local dst = table.move({ 1, 2, 3 }, 1, 3, 2, { 9 })
assert(same(dst, { 9, 1, 2, 3 }), "move into another table")
assert(same(table.move({ 1, 2 }, 3, 2, 1), { 1, 2 }), "move of an empty range")
assert(not pcall(table.move, {}, -1, math.maxinteger, 1), "move of too many elements")
local seen = {}
local proxy = setmetatable({}, { __index = function(_, k) return k * 10 end,
  __newindex = function(_, k, v) seen[k] = v end })
table.move(proxy, 1, 3, 5)
assert(seen[5] == 10 and seen[7] == 30, "move honours __index and __newindex")
assert(table.concat({ 1, 2, 3 }, "-") == "1-2-3" and table.concat({ "a", "b", "c" }, "", 2, 3) == "bc", "concat")
assert(select("#", table.unpack({ 1, 2, 3 })) == 3 and select(2, table.unpack({ 1, 2, 3 }, 2)) == 3, "unpack")
local sorted = { 5, 2, 9, 1 }
table.sort(sorted)
assert(same(sorted, { 1, 2, 5, 9 }), "sort")
table.sort(sorted, function(a, b) return a > b end)
assert(same(sorted, { 9, 5, 2, 1 }), "sort with a comparator")

assert(("key=value"):match("^([^=]+)=(.*)$") == "key", "match")
assert(select(2, ("a,b,,c"):gsub(",", ";")) == 3, "gsub count")
assert(("hello world"):find("o w", 1, true) == 5, "plain find")
assert(("hello"):find("l+") == 3, "pattern find")
local words = {}
for w in ("one two  three"):gmatch("%a+") do words[#words + 1] = w end
assert(same(words, { "one", "two", "three" }), "gmatch")
assert(("^x"):gmatch("^x")() == "^x", "gmatch: a leading ^ is a literal")
assert(("  trim me  "):match("^%s*(.-)%s*$") == "trim me", "trim")
assert(("(a(b)c)"):match("%b()") == "(a(b)c)" and ("THE (quick) fox"):find("%f[%a]%a+%f[%A]") == 1, "%b and %f")
assert(("abab"):match("(ab)%1") == "ab", "back-reference")
assert(("x"):rep(3, ",") == "x,x,x" and (""):rep(5) == "", "rep")
assert(string.byte("ABC", 1, -1) == 65 and select("#", string.byte("ABC", 1, -1)) == 3, "byte")
assert(string.format("%5.2f|%s", 3.14159, "x") == " 3.14|x", "format")
assert(string.unpack("<i4", string.pack("<i4", 7)) == 7 and string.packsize("i4") == 4, "pack")
assert(utf8.len("h\xc3\xa9") == 2 and utf8.codepoint("\xc3\xa9") == 233 and utf8.offset("h\xc3\xa9", 3) == 4, "utf8")
assert(tonumber("0x10") == 16 and tonumber("z", 36) == 35 and tonumber("nope") == nil, "tonumber")
assert(not pcall(string.find), "find without arguments still raises")
assert(not pcall(string.match, "x", "[a"), "a malformed pattern still raises")

-- Work that one call would do beyond any budget is refused, with a message
-- that says what to change; honest work on long text is not.
local aaa = string.rep("a", 40)
local ok4, e4 = pcall(string.find, aaa, string.rep("a*", 8) .. "b")
assert(not ok4 and e4:find("this pattern could take more than") and e4:find("simplify the pattern"), tostring(e4))
local ok5, e5 = pcall(string.match, string.rep("a", 3000), string.rep("a-", 5) .. "$")
assert(not ok5 and e5:find("string.match"), "a quadratic-to-the-fifth pattern on 3000 bytes: " .. tostring(e5))
local text = string.rep("a line of text, about forty bytes long\n", 2500) -- 100 kB
local lines = 0
for _ in text:gmatch("[^\n]+") do lines = lines + 1 end
assert(lines == 2500, "gmatch over 100 kB of lines")
assert(#text:gsub("%s+", " ") > 0 and text:match("^%s*(.-)%s*$"):sub(1, 6) == "a line", "gsub and trim on 100 kB")

-- The charged pcall, xpcall and error behave as the originals: results,
-- messages with the caller's position, handlers, and yields from inside a
-- protected call in a coroutine.
do
  local ok, a, b = pcall(function(x, y) return x + y, x * y end, 3, 4)
  assert(ok and a == 7 and b == 12, "pcall's results")
  local ok2, msg = pcall(function() error("boom") end)
  assert(not ok2 and msg:find("test_sandbox.lua:%d+: boom"), "error's position: " .. tostring(msg))
  local ok3, msg3 = pcall(function() error("plain", 0) end)
  assert(not ok3 and msg3 == "plain", "error level 0")
  local function inner() error("deeper", 2) end
  local ok4, msg4 = pcall(function() inner() end)
  assert(not ok4 and msg4:find("test_sandbox.lua:%d+: deeper"), "error level 2: " .. tostring(msg4))
  local ok5, t = pcall(error, { code = 7 })
  assert(not ok5 and t.code == 7, "a table as the error")
  local okx, hx = xpcall(function() error("x") end, function(m) return "handled: " .. m end)
  assert(not okx and hx:find("^handled: .*x$"), "xpcall's handler: " .. tostring(hx))
  local okv, v1, v2 = xpcall(function(p, q) return p, q end, print, "p", "q")
  assert(okv and v1 == "p" and v2 == "q", "xpcall passes arguments")
  assert(select("#", pcall(function() end)) == 1, "pcall of nothing returns true alone")
  local co = coroutine.wrap(function()
    local ok6, r = pcall(function() return coroutine.yield(1) + 1 end)
    coroutine.yield(ok6 and r)
    local ok7, r7 = xpcall(function() coroutine.yield(3); error("late") end, function(m) return m end)
    return not ok7 and r7:find("late") and "done"
  end)
  assert(co() == 1, "a yield inside pcall reaches the resumer")
  assert(co(41) == 42, "and the pcall goes on after the resume")
  assert(co() == 3, "a yield inside xpcall")
  assert(co() == "done", "xpcall's handler after a resume")
end
print("sandbox: ok")
