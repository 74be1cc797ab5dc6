-- The manual alphabet, last group, with Z as the second motion letter.
lesson {
  title = "The alphabet 3: S to Z",
  level = 1,
  description = "The letters S to Z (Z moves: the index draws a Z), then a quiz.",
  prerequisites = {"The alphabet 2: J to R"},
}

local group = {"S", "T", "U", "V", "W", "X", "Y", "Z"}
local notes = {
  S = "a fist, the thumb across the fingers",
  T = "the thumb between index and middle",
  U = "index and middle up, together",
  V = "index and middle up, apart",
  W = "three fingers up and apart",
  X = "the index hooked",
  Y = "thumb and little finger out",
  Z = "the index draws a Z",
}

view("front")
for _, letter in ipairs(group) do
  if letter == "Z" then
    play("Z", 1, "Z: " .. notes.Z)
    play("Z", 0.5, "Z again, slowly")
  else
    show(letter, letter .. ": " .. notes[letter])
    wait(1.5)
  end
end

say("Name the letter you see.")
for _, letter in ipairs(pick(group, 5)) do
  if letter == "Z" then play("Z") else show(letter) end
  local ok = ask("Which letter is this?", letter)
  record(letter, ok)
  if not ok then say("It was " .. letter .. ": " .. notes[letter] .. ".") end
end

say("Last: the whole alphabet, three letters at random.")
for _, letter in ipairs(pick("fingerspelling", 3)) do
  if letter == "J" or letter == "Z" then play(letter) else show(letter) end
  record(letter, (ask("Which letter is this?", letter)))
end
