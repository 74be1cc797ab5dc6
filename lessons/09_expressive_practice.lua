-- Expressive practice: make a letter with the hotkeys; the hand is graded joint by joint
-- against the library's shape, and a miss names the joint that is furthest off.
lesson {
  title = "Making the letters with the keyboard",
  level = 2,
  description = "Reproduce letters and handshapes with the letter keys: graded by how far "
             .. "each joint is from the target, with a hint and a second try.",
  prerequisites = {"Tutorial: the hotkeys and compact codes", "The alphabet 1: A to I"},
}

local static = {"A", "B", "C", "D", "E", "F", "G", "H", "I", "K", "L", "M", "N", "O", "P",
                "Q", "R", "S", "T", "U", "V", "W", "X", "Y"}

view("front")
say("Start from the neutral hand each time. Within 15 mm at every joint counts as right.")
for _, letter in ipairs(pick(static, 4)) do
  show(letter, "the target: " .. letter)
  local ok, _, hint = reproduce(letter, "make the letter " .. letter)
  if not ok then
    say("Not yet: " .. hint .. ". Adjust that joint and try again.")
    show(letter, letter .. " again")
    ok = reproduce(letter, "make the letter " .. letter .. " (second try)")
  end
  record(letter, ok)
end

say("Two handshapes from the paper's Table 1, with a stricter tolerance.")
for _, shape in ipairs(pick({"Bent", "Curved", "Bent V", "Flattened O", "Open"}, 2)) do
  show(shape, shape)
  local ok = reproduce(shape, "make the " .. shape .. " handshape", 10)
  record(shape, ok)
end
