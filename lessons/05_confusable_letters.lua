-- The letters students mix up most, set by set: each set side by side, then a choice among
-- only that set, so the difference itself is what is practised.
lesson {
  title = "Letters that look alike",
  level = 2,
  description = "A/S/T/M/N/E, U/V/R, K/P, G/H and I/J: what tells them apart, then a "
             .. "multiple-choice drill within each set.",
  prerequisites = {"The alphabet 3: S to Z"},
}

local sets = {
  { letters = {"A", "S", "T", "M", "N", "E"},
    tip = "Watch the thumb: beside the index (A), across the fingers (S), between index "
       .. "and middle (T), under two fingers (N) or three (M); E curls the fingertips onto it." },
  { letters = {"U", "V", "R"},
    tip = "Two fingers up: together (U), apart (V), crossed (R)." },
  { letters = {"K", "P"},
    tip = "The same shape; K points up, P points down." },
  { letters = {"G", "H"},
    tip = "Pointing sideways: one finger (G) or two (H)." },
  { letters = {"I", "J"},
    tip = "The same hand: I stays still, J moves." },
}

local function present(letter)
  if moves(letter) then play(letter) else show(letter) end
end

view("front")
for _, set in ipairs(sets) do
  say("Set: " .. table.concat(set.letters, " ") .. ". " .. set.tip)
  for _, letter in ipairs(set.letters) do
    present(letter)
    say(letter)
  end
  view("side")
  for _, letter in ipairs(set.letters) do present(letter) end
  view("front")
  -- Two questions per set (one for a pair), each a choice among that set only.
  local count = #set.letters > 2 and 2 or 1
  for _, letter in ipairs(pick(set.letters, count)) do
    present(letter)
    local ok = choose("Which letter is this?", set.letters, letter)
    record(letter, ok)
    if not ok then
      say("It was " .. letter .. ". " .. set.tip)
      present(letter)
    end
  end
end
