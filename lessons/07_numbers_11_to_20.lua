-- ASL numbers 11 to 20, after 0 to 10.
lesson {
  title = "Numbers 11 to 20",
  level = 2,
  description = "The number shapes Eleven to Twenty (several move), then a quiz.",
  prerequisites = {"Numbers 0 to 10"},
}

local names = {"Eleven", "Twelve", "Thirteen", "Fourteen", "Fifteen", "Sixteen", "Seventeen",
               "Eighteen", "Nineteen", "Twenty"}

view("front")
say("Eleven to fifteen flick or wiggle the raised fingers; sixteen to nineteen are ten "
    .. "followed by six to nine; twenty snaps the index and thumb.")
for i, name in ipairs(names) do
  play(name, 1, tostring(10 + i))
  wait(1)
end

say("Type the number you see, as digits or as a word.")
for _, i in ipairs(pick({1, 2, 3, 4, 5, 6, 7, 8, 9, 10}, 6)) do
  local name = names[i]
  play(name)
  local ok = ask("Which number is this?", {tostring(10 + i), name})
  record(name, ok)
  if not ok then
    say("It was " .. (10 + i) .. ". Watch it slowly.")
    play(name, 0.5)
  end
end

say("Mixed review: three numbers from 0 to 20.")
for _, name in ipairs(pick("number", 3)) do
  play(name)
  record(name, (ask("Which number is this?", name)))
end
