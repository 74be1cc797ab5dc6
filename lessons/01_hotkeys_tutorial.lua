-- For instructors: how the hand is posed from the keyboard, and what a compact code is
-- (the method of Adamo-Villani and Beni; docs/spec.md §1 and §2 in the repository).
lesson {
  title = "Tutorial: the hotkeys and compact codes",
  level = 0,
  description = "How every letter key moves one joint of the hand one step, and how the "
             .. "keystrokes compact into a short code you can store and share.",
}

view("front")
hand("right")
say("The hand starts in the neutral pose: flat, palm toward you, fingers up.")
show("", "the neutral pose (the empty code)")

say("Each letter moves one joint one step. Lower case moves it forward, upper case back.")
say("a b c d: the thumb (three bends, then the sideways turn of its base).")
show("a3", "a3: the thumb's base bends three steps of 10 degrees")
say("e f g h: the index; i j k l: the middle; m n o p: the ring; q r s t: the little finger.")
show("e9f9", "e9f9: the index bends at two joints")
say("u v w turn the wrist (roll, pitch, yaw, 20 degrees a step); x y z move it 1 cm.")
view("side")
show("v2", "v2: the wrist flexes 40 degrees")
view("front")

say("The order of the keys does not matter: the pose is a list of 26 step counts.")
say("The compact code writes each letter once, in alphabetical order, with its net count.")
local ok = ask("Type the compact code of the keystrokes  b a a  (alphabetical, counts after)",
                "a2b")
if not ok then say("Both a presses count: a2, then b once (a count of 1 is left out): a2b.") end
ok = ask("Type the compact code of  e e e E  (E takes one step back)", "e2")
if not ok then say("Three forward, one back: e2.") end
ok = ask("Type the compact code of  c C d D D  (a net count below zero is written in upper case)",
         "D")
if not ok then say("c and C cancel; d once and D twice leave one step back: D.") end

local yes = choose("Which letter turns the index finger sideways, away from the middle finger?",
                   {"e", "g", "h", "l"}, "h")
if not yes then say("h is the fourth index letter: its base joint turns toward the thumb side.") end
choose("Which keys move the ring finger?", {"i j k l", "m n o p", "q r s t"}, 2)

say("ASL shapes can be called up by name between zeros: 0B0 is the letter B.")
show("0B0", "0B0")
say("Now make the paper's Open hand: close the fingers (H, p, t2) and bend the thumb (a b c D4).")
local made, _, hint = reproduce("Open", "type the keys of the Open handshape")
if not made then
  say("Not quite: " .. hint .. ". Its code is abcD4Hpt2; try once more.")
  reproduce("Open", "type abcD4Hpt2")
end
say("That is all the method needs: letters, counts, and codes you can share as text.")
