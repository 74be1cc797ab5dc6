-- Receptive fingerspelling: watch a word, type it. The speed rises each round. After each
-- answer the player names the word and replays it with its letters highlighted (at half the
-- speed after a miss), so the student sees what they missed.
lesson {
  title = "Reading fingerspelled words",
  level = 3,
  description = "Watch whole words fingerspelled at 1.5, then 2.5, then 4 letters per "
             .. "second and type them; each is replayed with its letters, slowly after a miss.",
  prerequisites = {"The alphabet 3: S to Z", "Letters that look alike"},
}

local words = {
  "CAT", "DOG", "SUN", "HAT", "BOOK", "MILK", "FISH", "BLUE", "NAME", "HELP", "WATER",
  "HELLO", "THANK", "SCHOOL", "FAMILY", "FRIEND", "APPLE", "QUIZ", "JUMP", "ZERO",
}
local rounds = { {speed = 1.5, count = 3}, {speed = 2.5, count = 3}, {speed = 4, count = 3} }

view("front")
say("Read the whole word: do not try to name each letter as it goes by.")
local order = shuffle(words)
local next = 1
for _, round in ipairs(rounds) do
  say("Round at " .. round.speed .. " letters per second.")
  for _ = 1, round.count do
    local word = order[next]
    next = next + 1
    spell(word, round.speed)               -- no caption: the word is what is asked
    local ok = ask("Which word was spelled?", word)
    record(word, ok, round.speed)
  end
end
say("Repeat this lesson with another seed for new words.")
