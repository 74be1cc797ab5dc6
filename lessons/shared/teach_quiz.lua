-- Teach a group of items one by one, then quiz a few of them at random: the alphabet lessons'
-- shared shape. A lesson loads it with `local teach_quiz = require("teach_quiz")`.
local teach_quiz = {}

-- Shows an entry, playing it when it moves (J, Z, Ten), with an optional caption.
function teach_quiz.present(item, caption)
  if moves(item) then play(item, 1, caption) else show(item, caption) end
end

-- Shows every item of `group` with its note: a still one for a moment, a moving one played
-- twice, the second time slowly. `intro` (optional) is said first.
function teach_quiz.teach(group, notes, intro)
  view("front")
  if intro then say(intro) end
  for _, item in ipairs(group) do
    if moves(item) then
      play(item, 1, item .. ": " .. notes[item])
      play(item, 0.5, item .. " again, slowly")
    else
      show(item, item .. ": " .. notes[item])
      wait(1.5)
    end
  end
end

-- Says `options.intro`, then asks about `options.count` (default 5) items of `group` picked at
-- random, recording each answer. After a miss it names the item with its note, and with
-- `options.reteach` shows it once more with its name.
function teach_quiz.quiz(group, notes, options)
  local question = options.question or "Which letter is this?"
  say(options.intro)
  for _, item in ipairs(pick(group, options.count or 5)) do
    teach_quiz.present(item)
    local ok = ask(question, item)
    record(item, ok)
    if not ok then
      say("It was " .. item .. ": " .. notes[item] .. ".")
      if options.reteach then show(item, item) end
    end
  end
end

return teach_quiz
