-- ASL numbers 0 to 10, from the paper's Table 2 (Ten is its three-key animation).
lesson {
  title = "Numbers 0 to 10",
  level = 1,
  description = "The number shapes Zero to Ten, then: which number is this?",
}

local names = {"Zero", "One", "Two", "Three", "Four", "Five", "Six", "Seven", "Eight", "Nine",
               "Ten"}
local notes = {
  Six = "the little finger touches the thumb",
  Seven = "the ring finger touches the thumb",
  Eight = "the middle finger touches the thumb",
  Nine = "the index touches the thumb",
  Ten = "a thumb-up fist that shakes",
}

view("front")
say("Watch the numbers. From six to nine, look at which finger touches the thumb.")
for value, name in ipairs(names) do
  local caption = tostring(value - 1) .. (notes[name] and (": " .. notes[name]) or "")
  if moves(name) then play(name, 1, caption) else show(name, caption) end
  wait(1)
end

say("Type the number you see, as digits (7) or as a word (seven).")
for _, value in ipairs(pick({0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 6)) do
  local name = names[value + 1]
  if moves(name) then play(name) else show(name) end
  local ok = ask("Which number is this?", {tostring(value), name})
  record(name, ok)
  if not ok then say("It was " .. value .. (notes[name] and (": " .. notes[name]) or ".")) end
end
