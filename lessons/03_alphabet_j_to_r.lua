-- The manual alphabet, second group, with J as the first motion letter.
lesson {
  title = "The alphabet 2: J to R",
  level = 1,
  description = "The letters J to R (J moves: an I hand that draws a J), then a quiz.",
  prerequisites = {"The alphabet 1: A to I"},
}

local group = {"J", "K", "L", "M", "N", "O", "P", "Q", "R"}
local notes = {
  J = "an I hand that draws a J in the air",
  K = "index up, middle forward, the thumb between them",
  L = "thumb and index make an L",
  M = "the thumb under three fingers",
  N = "the thumb under two fingers",
  O = "all fingertips touch the thumb in a ring",
  P = "a K that points down",
  Q = "a G that points down",
  R = "index and middle crossed",
}

view("front")
say("Watch each letter. J is not a still shape: it moves.")
for _, letter in ipairs(group) do
  if letter == "J" then
    play("J", 1, "J: " .. notes.J)
    play("J", 0.5, "J again, slowly")
  else
    show(letter, letter .. ": " .. notes[letter])
    wait(1.5)
  end
end

say("Name the letter you see.")
for _, letter in ipairs(pick(group, 5)) do
  if letter == "J" then play("J") else show(letter) end
  local ok = ask("Which letter is this?", letter)
  record(letter, ok)
  if not ok then say("It was " .. letter .. ": " .. notes[letter] .. ".") end
end
say("Next: the letters S to Z.")
