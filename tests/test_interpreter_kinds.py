"""Words for several types at once and words that are not the room's obstacles, on the real
sentence model and WordNet: "the rest", "everything except ...", kinds ("every animal"), a
possessive before another type ("the potter's wheel"), the robot's own parts and the user's body."""

from __future__ import annotations

import pytest

from chatmpc_cli.interpreter import Interpreter, polarity

ROOM = ("cat", "sofa", "bookshelf", "bicycle")
WARD = ("dog", "armchair", "nurse", "oxygen tank")
STUDIO = ("potter", "pottery wheel", "tool chest")


@pytest.fixture(scope="module")
def paper():
    return Interpreter(("vase", "toy")).load()


def marker(paper, types, prompt):
    return dict(paper.with_types(types).extract(prompt).marker)


@pytest.mark.slow
@pytest.mark.parametrize("types, prompt, expected", [
    # the others: every type the prompt does not name
    (ROOM, "Keep clear of the cat; everything else you may pass closely.", (-1, +1, +1, +1)),
    (ROOM, "Be gentle with the bookshelf, the others can be passed tighter.", (+1, +1, -1, +1)),
    # everything except: left out of that clause, read in its own
    (ROOM, "Go closer to all of them except the cat.", (0, +1, +1, +1)),
    (ROOM, "You may hug everything but the bicycle.", (+1, +1, +1, 0)),
    (ROOM, "Pass closer to everything apart from the sofa, which needs a wide berth.", (+1, -1, +1, +1)),
    (ROOM, "Everything except the cat can be passed a bit closer.", (0, +1, +1, +1)),   # the predicate after
    (ROOM, "All of them but the sofa need more room.", (-1, 0, -1, -1)),
    # a kind of obstacle names the types below it
    (WARD, "Give the animals more room.", (-1, 0, 0, 0)),
    (WARD, "Please be careful around the people here.", (0, 0, -1, 0)),
    (WARD, "The furniture is sturdy, you can pass it closer.", (0, +1, 0, 0)),
    (WARD, "Keep your distance from the pet.", (-1, 0, 0, 0)),
    (WARD, "Keep more distance from the animal doctor.", (0, 0, 0, 0)),     # a doctor, not an animal
    (("penguin", "feed bucket", "tortoise"), "The little birds need more space.", (-1, 0, 0)),   # a kind of animal
    (("penguin", "feed bucket", "tortoise"), "You can go nearer the big reptile.", (0, 0, +1)),
    (("workbench", "lawn mower"), "Mind the bench, the tools fall off it easily.", (-1, 0)),  # no kind of artefact
    (("bride", "dj booth"), "If it's no trouble, please give the bride more room.", (-1, 0)),
    (("x-ray machine", "dentist"), "Further from the dentist and the x-ray machine.", (-1, -1)),
    (("shopping cart", "shopper"), "You can go closer to the shoping cart.", (+1, 0)),    # the longest match
    (("dj booth", "bride"), "u can get closer to teh dj boot", (+1, 0)),
    (("tent", "campfire"), "the tent is just thin nylon, it'd rip if you touch it", (-1, 0)),
    # the ones left out, before or after, and a reason of their own
    (ROOM, "Everything except the cat, which scratches, can be passed closer.", (-1, +1, +1, +1)),
    (ROOM, "You can go closer to all of them except the sofa, which is new.", (+1, 0, +1, +1)),
    (ROOM, "Apart from the bicycle, you can pass everything closer.", (+1, +1, +1, 0)),
    (ROOM, "Keep away from the cat; other than that you can go closer to everything.", (-1, +1, +1, +1)),
    (ROOM, "Everything was fine apart from the cat, which you nearly ran over.", (-1, 0, 0, 0)),
    (ROOM, "The rest of the hallway is clear, but the sofa needs room.", (0, -1, 0, 0)),
    # everything and everyone said of all things and people, not of the obstacles
    (ROOM, "The cat chews everything, keep away from her.", (-1, 0, 0, 0)),
    (WARD, "The dog barks at everyone, keep your distance.", (-1, 0, 0, 0)),
    (WARD, "Anyone could trip over the oxygen tank, keep away from it.", (0, 0, 0, -1)),
    # the plural owner, what it is compared to, a word of a name before another type's name
    (("toddler", "fish tank"), "The kids' fish tank is fragile, keep away from it.", (0, -1)),
    (("statue", "security guard"), "The guard is like a statue, he won't move, pass closer.", (0, +1)),
    (("glass case", "vase"), "The glass vase is priceless, stay away.", (0, -1)),
    # a possessive before another type, the robot's parts, the user's body
    (STUDIO, "You can pass the potter's wheel closer.", (0, +1, 0)),
    (STUDIO, "The wheels on your robot are squeaking.", (0, 0, 0)),
    (STUDIO, "My chest hurts from carrying clay all day.", (0, 0, 0)),
])
def test_words_for_several_types_and_words_that_are_none(paper, types, prompt, expected):
    assert marker(paper, types, prompt) == dict(zip(types, expected)), prompt


@pytest.mark.parametrize("clause, sign", [
    ("don't NOT keep your distance from the object", -1),          # a doubled negation cancels
    ("it's only a cardboard object, nothing to worry about", +1),  # a minimizer: it does not matter
    ("take the long way around the object", -1),
    ("you circled the object like it was a bomb", +1),             # mocking the caution of the last run
    ("treat the object like it is made of glass", -1),
    ("the object kicks when startled", -1),
    ("the object is calm and old", +1),
    ("that object weighs ninety kilos", +1),
    ("the object is empty but tips over easily", -1),              # what it is like outweighs its state
    ("the object cables are lying all over the place", -1),
    ("its base is glued to the floor", +1),
    ("the object is carrying a tray of syringes", -1),        # a plural of a word for harm
    ("they're just barrels", +1),
    ("it was just repainted", -1),                             # 'just' of time is no minimizer
    ("one bump brings it all down", -1),
    ("the object chicks only hatched last week", -1),
    ("it's a fake one made of styrofoam", +1),
    ("she's used to you", +1),
    ("the object has a tower of cakes that topples if you breathe on it", -1),   # 'that' is no excess here
    # harm outweighs what reassures, and a comparison says which way the last run erred
    ("the object weighs 80 kilos but it rolls into things", -1),
    ("the object was glued together and is still wobbly", -1),
    ("the object is soft and cuddly but easily scared", -1),
    ("go easy on the object", -1),
    ("the object is so easy to knock over", -1),
    ("you drove past the object like a maniac", -1),
    ("the object is cheap and covered in scratches already", +1),
    ("the object is built like a tank", +1),                    # not 'like a maniac'
    ("those objects weigh a ton and they don't budge", +1),
    ("it weighs like 150 kilos, nothing's going to happen to it", +1),
])
def test_reasons_and_idioms_of_the_polarity_layer(clause, sign):
    assert polarity(clause).sign == sign, (clause, polarity(clause))
