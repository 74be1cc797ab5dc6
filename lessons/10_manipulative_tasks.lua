-- The paper's manipulative tasks: hands that hold or work on something (the bowling ball
-- fit and the infant CPR compression of Adamo-Villani and Beni, and everyday grips).
lesson {
  title = "Hands at work: grips and manipulative tasks",
  level = 3,
  description = "Watch the hand hold a pen, a screwdriver, a bowling ball and perform infant "
             .. "CPR compressions; tell the tasks apart; reproduce a grip.",
  prerequisites = {"Making the letters with the keyboard"},
}

local tasks = entries("manipulative")

view("side")
say("These hands are not signs: they show how a hand holds and moves things.")
for _, name in ipairs(tasks) do
  play(name, 1, name)
  wait(1)
end
view("front")
play("Infant CPR Compression", 0.5, "CPR slowly: the wrist moves down before it pitches")

say("Which task is this?")
for _, name in ipairs(pick(tasks, 3)) do
  play(name)
  local choices = {name}
  for _, other in ipairs(pick(tasks, #tasks)) do
    if other ~= name and #choices < 4 then choices[#choices + 1] = other end
  end
  choices = shuffle(choices)
  record(name, (choose("Which task is this?", choices, name)))
end

local grip = pick({"Pen Grip", "Precision Grip", "Cylinder Grasp", "Tool Grip"})
show(grip, grip)
local ok, _, hint = reproduce(grip, "make the " .. grip .. " with the keys", 20)
if not ok then say("Closest joint to fix: " .. hint .. ".") end
record(grip, ok)
