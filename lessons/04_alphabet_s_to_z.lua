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

local teach_quiz = require("teach_quiz")
teach_quiz.teach(group, notes)
teach_quiz.quiz(group, notes, {intro = "Name the letter you see."})

say("Last: the whole alphabet, three letters at random.")
for _, letter in ipairs(pick("fingerspelling", 3)) do
  teach_quiz.present(letter)
  record(letter, (ask("Which letter is this?", letter)))
end
