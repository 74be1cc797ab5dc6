-- The manual alphabet, first group: watch each letter, then name letters shown at random.
lesson {
  title = "The alphabet 1: A to I",
  level = 1,
  description = "The letters A to I one by one, then a short quiz: which letter is this?",
  prerequisites = {},
}

local group = {"A", "B", "C", "D", "E", "F", "G", "H", "I"}
local notes = {
  A = "a fist, the thumb against the side of the index",
  B = "the fingers straight and together, the thumb across the palm",
  C = "the hand curved like the letter C",
  D = "the index up, the other fingers touch the thumb",
  E = "the fingertips bent down onto the thumb",
  F = "index and thumb touch, the other fingers spread up",
  G = "index and thumb point sideways, parallel",
  H = "index and middle point sideways together",
  I = "the little finger up, the others in a fist",
}

local teach_quiz = require("teach_quiz")
teach_quiz.teach(group, notes, "Watch each letter of the first group. "
                               .. "Look at the thumb as much as at the fingers.")
teach_quiz.quiz(group, notes,
                {intro = "Now name the letter you see. Type it and press Enter.", reteach = true})
say("Next: the letters J to R.")
