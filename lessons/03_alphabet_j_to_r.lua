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

local teach_quiz = require("teach_quiz")
teach_quiz.teach(group, notes, "Watch each letter. J is not a still shape: it moves.")
teach_quiz.quiz(group, notes, {intro = "Name the letter you see."})
say("Next: the letters S to Z.")
