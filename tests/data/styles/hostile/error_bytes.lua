-- expect: error_bytes.lua:4: bad \xff\xfe bytes \x1b[2J and a \x07bell
-- A message with invalid UTF-8 and terminal escapes reaches the terminal as
-- one clean line: stray bytes and control characters become \xNN.
error("bad \255\254 bytes \27[2J and a \7bell\nand a second line")
