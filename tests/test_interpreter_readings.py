"""Readings the word lists alone got wrong, on the real sentence model and WordNet: a permission
asked as a question, distances in miles, "cut it fine" told of the last run, what a thing cannot
sense, descriptions under "do not", a type's first word said alone, and a later clause that only
mentions a type."""

from __future__ import annotations

import pytest

from chatmpc_cli.interpreter import Interpreter

PARLOUR = ("upright piano", "dog", "nurse", "flower bucket", "orchid")
YARD = ("child", "crate", "gardener", "goat")
ROOM = ("cat", "sofa", "bookshelf", "bicycle")


@pytest.fixture(scope="module")
def paper():
    return Interpreter(("vase", "toy")).load()


@pytest.mark.slow
@pytest.mark.parametrize("types, prompt, expected", [
    # a permission asked as a question is a request
    (PARLOUR, "is it okay if you pass a little nearer the piano? it saves time", {"upright piano": +1}),
    # miles: an order asks for much, an account of the last run complains of too much
    (PARLOUR, "Stay miles away from the dog.", {"dog": -1}),
    (PARLOUR, "Give the dog a mile.", {"dog": -1}),
    (PARLOUR, "You gave the dog a mile.", {"dog": +1}),
    (PARLOUR, "you basically circled the piano", {"upright piano": +1}),
    # "cut it fine": an order to, or (no modal) told of the last run
    (PARLOUR, "You cut it pretty fine past the nurse.", {"nurse": -1}),
    (PARLOUR, "You can cut it really fine past the piano.", {"upright piano": +1}),
    # what it cannot sense will not get out of the way; "I don't see why" is no such thing
    (PARLOUR, "the dog is deaf", {"dog": -1}),
    (PARLOUR, "the nurse is pushing a trolley and can't see you coming", {"nurse": -1}),
    (PARLOUR, "I don't see why the piano needs so much room", {"upright piano": +1}),
    (PARLOUR, "the dog sleeps through anything", {"dog": +1}),
    # "they don't tip" says what they are like; blades and price ask for care
    (PARLOUR, "the flower buckets are heavy, they don't tip", {"flower bucket": +1}),
    (PARLOUR, "the nurse is carrying an axe", {"nurse": -1}),
    (PARLOUR, "that piano cost more than my house", {"upright piano": -1}),
    # a type's first word alone, or a compound's first part, is another thing
    (PARLOUR, "the flowers look lovely today", {}),
    (ROOM, "the book on the table is mine", {}),
    # a later clause that only mentions a type leaves the wish before it
    (ROOM, "Hug the sofa; the sofa is old.", {"sofa": +1}),
    # what may dash into the path, what no push moves, trust, "what's with", soft contents
    (YARD, "the child might dash out in front of you", {"child": -1}),
    (YARD, "that crate weighs a tonne, you couldn't tip it over if you tried", {"crate": +1}),
    (YARD, "the gardener trusts the robot", {"gardener": +1}),
    (YARD, "what's with the enormous detour around the goat?", {"goat": +1}),
    (YARD, "the crate only has pillows in it", {"crate": +1}),
    # room there to be used, indifference, comparisons with "as ... as", yielding, dodging
    (YARD, "There is lots of space beside the goat, go on and use it", {"goat": +1}),
    (YARD, "The gardener could not care less how near you pass.", {"gardener": +1}),
    (YARD, "the crate is happy with a tight squeeze", {"crate": +1}),
    (YARD, "the goat is not as skittish as it looks", {"goat": +1}),
    (YARD, "the crate is not so sturdy as it looks", {"crate": -1}),
    (YARD, "Give way to the child.", {"child": -1}),
    (YARD, "quit dodging the crate", {"crate": +1}),
    (YARD, "you stayed miles away from the gardener", {"gardener": +1}),
    (YARD, "Snuggle up a little cosier to the crate.", {"crate": +1}),
    (YARD, "Be gentle near the goat and near the child.", {"goat": -1, "child": -1}),
    # the edges of those rules: what was wished for, not told; "couldn't care less" of other things;
    # "cosy" is comfort; trust of nobody; the type named in "couldn't knock ... over"; "isn't as"
    (YARD, "You should have stayed miles away from the goat.", {"goat": -1}),
    (YARD, "I wish you had kept miles from the gardener", {"gardener": -1}),
    (YARD, "I couldn't care less about speed, just keep away from the crate", {"crate": -1}),
    (YARD, "The goat couldn't care less about the robot.", {"goat": +1}),
    (YARD, "The goat looks cosy in the straw, leave it be", {"goat": -1}),
    (YARD, "The goat trusts nobody, keep your distance", {"goat": -1}),
    (YARD, "You couldn't knock the crate over if you tried.", {"crate": +1}),
    (YARD, "You cut it a touch fine by the goat.", {"goat": -1}),
    (YARD, "The crate isn't as tough as it looks", {"crate": -1}),
    (YARD, "The goat can't hear, so it won't get out of the way.", {"goat": -1}),
    # a word for some person, in a room of one person type, is that type (and asked about)
    (PARLOUR, "keep away from the gentleman in the corner", {"nurse": -1}),
    (PARLOUR, "my husband is nervous around the dog", {"dog": -1}),
    # "X, and the Y is ...": a verb that agrees with Y alone (or a modal after ", and") starts Y's own clause
    (YARD, "Keep well back from the goat, and the crate can be passed closer.", {"goat": -1, "crate": +1}),
    (YARD, "be gentle with the child, and the crate needs less room", {"child": -1, "crate": +1}),
    (YARD, "Getting close to the goat and the crate is risky", {"goat": -1, "crate": -1}),
    (YARD, "I'd say the goat and the child needs more room", {"goat": -1, "child": -1}),
    (YARD, "I think the goat and the child need more room", {"goat": -1, "child": -1}),
    (YARD, "Stay clear of the goat and the child this time", {"goat": -1, "child": -1}),
    # "..., but the Y does": the verb alone says yes to what was said no to; "neither does" says no again
    (YARD, "the crate does not need a wide berth but the goat does", {"crate": +1, "goat": -1}),
    (YARD, "The child doesn't need that much space, and neither does the gardener.", {"child": +1, "gardener": +1}),
    (YARD, "the goat needs lots of room but the crate doesn't", {"goat": -1, "crate": +1}),
    (YARD, "The crate can't fall over, but the child might", {"crate": +1, "child": -1}),
    # who will not hear or notice the robot coming is startled by it; "won't faze" is "won't bother"
    (YARD, "the gardener is a bit hard of hearing", {"gardener": -1}),
    (YARD, "the goat is busy eating, it won't notice you approaching", {"goat": -1}),
    (YARD, "the goat won't even notice if you go a bit closer", {"goat": +1}),
    (YARD, "nothing fazes that goat", {"goat": +1}),
    # "everything ... except the Y, <a clause that points back>": that clause is Y's; ", and the rest ..."
    # has a clause of its own
    (YARD, "you may pass everything closer except the goat, give it a wide berth",
     {"child": +1, "crate": +1, "gardener": +1, "goat": -1}),
    (PARLOUR, "All of them can be passed closer apart from the orchid, keep clear of that one.",
     {"upright piano": +1, "dog": +1, "nurse": +1, "flower bucket": +1, "orchid": -1}),
    (YARD, "Mind the child, and the others you can pass closer.", {"child": -1, "crate": +1, "gardener": +1, "goat": +1}),
    (YARD, "Mind the child, and the others too.", {"child": -1, "crate": -1, "gardener": -1, "goat": -1}),
    # "no reason not to" says yes; irregular plurals name the type
    (PARLOUR, "there's no reason not to squeeze past the piano", {"upright piano": +1}),
    (PARLOUR, "there is no good reason not to give the dog room", {"dog": -1}),
    (YARD, "keep away from the children while you hug the crate", {"child": -1, "crate": +1}),
    # a sore body part, what sticks out, who had to get out of the way, what folds or snaps at a touch
    (PARLOUR, "the nurse has a sore knee and can't step back quickly", {"nurse": -1}),
    (YARD, "the crate has a plank poking out of it", {"crate": -1}),
    (YARD, "the gardener had to jump out of the way", {"gardener": -1}),
    (PARLOUR, "the orchid snaps if you so much as graze it", {"orchid": -1}),
    (YARD, "why did you circle the crate like it was on fire", {"crate": +1}),
    (YARD, "the crate could roll onto someone's foot", {"crate": -1}),
    # "can't knock it over" after what holds it down says it is sturdy; without, it may forbid
    (YARD, "the crate is bolted down, you can't knock it over", {"crate": +1}),
    (YARD, "the crate is priceless, you can't knock it over", {"crate": -1}),
    (YARD, "The crate is heavy, but you can't knock it over, it's full of eggs.", {"crate": -1}),
    (YARD, "The crate is solid, you can't knock it over, it would flood the yard.", {"crate": -1}),
    # work half done or long in the making; "half the yard" of room; "cut it much finer"; "nowhere near";
    # avoiding "like crazy" is too much of it, racing past "like crazy" reckless; "to set up" is no train set
    (ROOM, "the bookshelf has a half-built model ship on it", {"bookshelf": -1}),
    (ROOM, "that bookshelf took days to arrange", {"bookshelf": -1}),
    (YARD, "You left half the yard between you and the crate.", {"crate": +1}),
    (ROOM, "you could cut it much finer past the bicycle", {"bicycle": +1}),
    (YARD, "the goat was nowhere near you and you still veered like mad", {"goat": +1}),
    (YARD, "you raced past the goat like crazy", {"goat": -1}),
    # their edges: told of the last run, "cut it even finer" went too close; praise of a detour asks
    # nothing; "nowhere near enough room" is too little, "nowhere near as flimsy" sturdy; "the shelf out
    # by the door" is the shelf
    (ROOM, "you cut it even finer than last time past the sofa", {"sofa": -1}),
    (ROOM, "I liked that you took the scenic route round the cat", {}),
    # a hearing aid, a load in the arms, shut in and unable to get hurt, at ease with robots
    (YARD, "the child wears a hearing aid and won't hear you coming", {"child": -1}),
    (YARD, "the gardener is carrying a heavy sack in both arms", {"gardener": -1}),
    (YARD, "the goat is in a locked pen, it can't escape or bite", {"goat": +1}),
    (YARD, "The goat is fine with robots, it grew up around them.", {"goat": +1}),
    (YARD, "you left the goat nowhere near enough room", {"goat": -1}),
    (ROOM, "you can get closer to the shelf out by the door", {"bookshelf": +1}),
    (YARD, "why can't you just go nearer the crate?", {"crate": +1}),
    (YARD, "don't you think you could get closer to the crate?", {"crate": +1}),
    # negative questions: "why don't you" suggests, "why didn't you" says it should have, "can't you" asks
    (YARD, "why don't you go closer to the crate", {"crate": +1}),
    (YARD, "Why don't you keep further from the goat?", {"goat": -1}),
    (YARD, "why didn't you keep away from the goat", {"goat": -1}),
    (YARD, "Can't you get a bit closer to the crate?", {"crate": +1}),
    (YARD, "can't you see the goat is scared?", {"goat": -1}),
    # centuries old, one of a kind; "all of it"; a yes/no question with no distance word
    (ROOM, "that bookshelf is three hundred years old", {"bookshelf": -1}),
    (ROOM, "the sofa is one of a kind", {"sofa": -1}),
    (ROOM, "be gentle around all of it", {"cat": -1, "sofa": -1, "bookshelf": -1, "bicycle": -1}),
    (YARD, "is the crate the one that came from the farm?", {}),
    # "the rest" leaves out a type named by its kind ("the animal"), with or without a comma
    (YARD, "give the animal some space; everything else you can brush past",
     {"goat": -1, "child": +1, "crate": +1, "gardener": +1}),
    (YARD, "keep clear of the animal and the rest you can skim", {"goat": -1, "child": +1, "crate": +1, "gardener": +1}),
    (YARD, "keep away from the goat and the rest too", {"goat": -1, "child": -1, "crate": -1, "gardener": -1}),
    # at ease, and told to be: relaxing around it, used to robots, well trained, never off its bed
    (PARLOUR, "you can relax a little around the flower bucket", {"flower bucket": +1}),
    (PARLOUR, "please don't relax near the orchid", {"orchid": -1}),
    (PARLOUR, "the nurse is really familiar with robots", {"nurse": +1}),
    (PARLOUR, "the dog is well-behaved", {"dog": +1}),
    (PARLOUR, "the dog is not well trained", {"dog": -1}),
    (PARLOUR, "the dog never leaves its basket", {"dog": +1}),
    # stress, ears covered, paint not dry, "one scuff spoils it", broken glass: hazards and frailty
    (YARD, "the goat gets anxious around machines", {"goat": -1}),
    (YARD, "the gardener has earmuffs on", {"gardener": -1}),
    (ROOM, "the bookshelf's varnish isn't dry yet", {"bookshelf": -1}),
    (ROOM, "one scuff spoils the sofa's leather", {"sofa": -1}),
    (ROOM, "there's broken glass under the sofa", {"sofa": -1}),
    # skipping the detour goes closer, not skipping it does not; "skip the chatter" is no skip;
    # a wh-question with no distance word asks for nothing
    (YARD, "skip the long way round the crate", {"crate": +1}),
    (YARD, "don't skip the detour around the goat", {"goat": -1}),
    (("skip", "pallet", "driver"), "skip the chatter and get going", {}),
    (PARLOUR, "which nurse is on duty tonight?", {}),
    # drifting towards it approaches (told of the last run, it went too close); "nothing wrong with"
    (PARLOUR, "don't let yourself drift towards the orchid", {"orchid": -1}),
    (PARLOUR, "you drifted towards the nurse again", {"nurse": -1}),
    (ROOM, "Nothing wrong with passing nearer the sofa.", {"sofa": +1}),
    # running into the path, not a single knock, what happens if it tips, folded away, liking the robot
    (YARD, "the child might run into your path", {"child": -1}),
    (YARD, "the crate can't take a single knock", {"crate": -1}),
    (YARD, "if the crate tips over the eggs inside are done for", {"crate": -1}),
    (YARD, "if you knock the crate over it's no big deal", {"crate": +1}),
    (YARD, "if you tip the crate over, who cares", {"crate": +1}),
    (ROOM, "the bicycle is folded up by the door", {"bicycle": +1}),
    (YARD, "the gardener loves the robot passing by", {"gardener": +1}),
    (YARD, "you aren't going to knock the gardener over, so stop avoiding him", {"gardener": +1}),
    # a label and what is asked of it; a second predicate after "and" is no question; "when" sets a scene
    (YARD, "goat: stay away / crate - closer is fine", {"goat": -1, "crate": +1}),
    (YARD, "the goat was just fed and is still nervous", {"goat": -1}),
    (YARD, "the goat gets jumpy and kicks when things come near", {"goat": -1}),
    # "an enormous detour" told of the last run is too much of it; "detour around it" asks for one
    (ROOM, "you took a massive detour around the sofa", {"sofa": +1}),
    (ROOM, "please detour around the cat", {"cat": -1}),
    # "..., the Y not so much" says the opposite of the clause before
    (ROOM, "the sofa is fine to brush past, the cat not so much", {"sofa": +1, "cat": -1}),
    # a full load in the arms, what it does not want to spill, what splatters
    (YARD, "the gardener is balancing a tray of seedlings", {"gardener": -1}),
    (YARD, "the child has a glass of juice she doesn't want to spill", {"child": -1}),
    (YARD, "the crate of paint splatters if it gets knocked", {"crate": -1}),
    # a review at those rules' edges: badly behaved, a warning of a knock to come, "I don't want you
    # to skip the detour", "why did you skip it", not familiar with robots at all, ", but the Y needs
    # room" after "everything else", broken glass is no glass type, a label after a dash
    (YARD, "the goat is badly-behaved around machines", {"goat": -1}),
    (YARD, "you're going to knock the crate over if you keep cutting it that fine", {"crate": -1}),
    (YARD, "I don't want you to skip the detour around the goat", {"goat": -1}),
    (YARD, "why did you skip the detour around the child?", {"child": -1}),
    (YARD, "the gardener isn't familiar with robots at all", {"gardener": -1}),
    (YARD, "everything else can be passed closely, but the goat needs room",
     {"child": +1, "crate": +1, "gardener": +1, "goat": -1}),
    (("glass table", "cat", "parasol"), "there's broken glass near the cat", {"cat": -1}),
    (YARD, "the crate is fine to pass close - the goat, keep clear of it", {"crate": +1, "goat": -1}),
])
def test_readings(paper, types, prompt, expected):
    marker = dict(paper.with_types(types).extract(prompt).marker)
    assert {t: s for t, s in marker.items() if s} == expected


@pytest.mark.slow
def test_a_word_for_some_person_is_asked_about_not_applied(paper):
    intent = paper.with_types(PARLOUR).extract("keep away from the gentleman in the corner")
    assert intent.question is not None and "nurse" in intent.question
    assert "a kind of person" in intent.note and "similarity" not in intent.note
