"""Scripted input for `phong run`: the keys and mouse events delivered between frames.

`--keys "m m Up ctrl+s Esc"`: each token one key, pressed and released: one character
(glutKeyboardFunc gets it as bytes, as PyOpenGL passes it), a name (Esc, Enter, Space, Tab,
Backspace, Delete: keyboard keys; Up, Down, Left, Right, PageUp, PageDown, Home, End,
Insert, F1-F12: glutSpecialFunc's), with shift+, ctrl+ and alt+ prefixes (glutGetModifiers;
shift+a types b"A", ctrl+c b"\x03", as freeglut passes them).

`--mouse "left,200,150 right,10,10,down drag,40,30 move,5,5 wheelup,100,100"`: each token
`button,x,y` (a press and a release there), `button,x,y,down|up`, `drag,x,y` (glutMotionFunc,
a button held), or `move,x,y` (glutPassiveMotionFunc); x, y in window pixels from the top
left, as GLUT gives them. Buttons: left, middle, right, wheelup, wheeldown (freeglut's 3, 4).
"""

from __future__ import annotations

from dataclasses import dataclass

from phong.errors import InputError

KEY_NAMES = {"esc": b"\x1b", "escape": b"\x1b", "enter": b"\r", "return": b"\r",
             "space": b" ", "tab": b"\t", "backspace": b"\x08", "delete": b"\x7f"}
# GLUT_KEY_* (glut.h)
SPECIAL = {"f1": 1, "f2": 2, "f3": 3, "f4": 4, "f5": 5, "f6": 6, "f7": 7, "f8": 8, "f9": 9,
           "f10": 10, "f11": 11, "f12": 12, "left": 100, "up": 101, "right": 102, "down": 103,
           "pageup": 104, "pagedown": 105, "home": 106, "end": 107, "insert": 108}
MODIFIERS = {"shift": 1, "ctrl": 2, "alt": 4}  # GLUT_ACTIVE_SHIFT, _CTRL, _ALT
BUTTONS = {"left": 0, "middle": 1, "right": 2, "wheelup": 3, "wheeldown": 4}
_KEY_HELP = ("one character, or a name: Esc, Enter, Space, Tab, Backspace, Delete, Up, Down, "
             "Left, Right, PageUp, PageDown, Home, End, Insert, F1-F12, each with optional "
             "shift+, ctrl+, alt+")


@dataclass(frozen=True)
class Event:
    """One scripted step, delivered in one gap between frames.

    kind : "key" (glutKeyboardFunc then glutKeyboardUpFunc), "special" (glutSpecialFunc then
        glutSpecialUpFunc), "click" (glutMouseFunc down then up), "down", "up" (one
        glutMouseFunc call), "drag" (glutMotionFunc), "move" (glutPassiveMotionFunc)
    key : bytes for "key", the GLUT_KEY_* code for "special", the button for mouse events
    x, y : the pointer, window pixels from the top left (None: where the pointer last was)
    modifiers : GLUT_ACTIVE_* bits while it is delivered
    """

    kind: str
    key: object = None
    x: int | None = None
    y: int | None = None
    modifiers: int = 0


def parse_keys(text: str, where: str = "--keys") -> list[Event]:
    """The events of a --keys script (module docstring)."""
    events = []
    for token in text.split():
        if len(token) > 1 and token.endswith("++"):  # "ctrl++": the + key
            *mods, name = token[:-2].split("+") + ["+"]
            mods = [m for m in mods if m]
        else:
            *mods, name = token.split("+") if len(token) > 1 else [token]
        if name == "":
            raise InputError(f"key {token!r}: a modifier with no key; expected {_KEY_HELP}",
                             where=where)
        bits = 0
        for m in mods:
            if m.lower() not in MODIFIERS:
                raise InputError(f"key {token!r}: unknown modifier {m!r}; expected shift, ctrl "
                                 "or alt", where=where)
            bits |= MODIFIERS[m.lower()]
        if len(name) == 1:
            ch = name.upper() if bits & 1 else name  # shift+a types "A", as freeglut passes it
            if bits & 2 and ch.upper() in "@ABCDEFGHIJKLMNOPQRSTUVWXYZ[\\]^_":
                ch = chr(ord(ch.upper()) - 64)  # ctrl+c is "\x03", as X's keymap makes it
            events.append(Event("key", ch.encode("latin-1", "replace"), modifiers=bits))
        elif name.lower() in KEY_NAMES:
            events.append(Event("key", KEY_NAMES[name.lower()], modifiers=bits))
        elif name.lower() in SPECIAL:
            events.append(Event("special", SPECIAL[name.lower()], modifiers=bits))
        else:
            raise InputError(f"key {token!r}; expected {_KEY_HELP}", where=where)
    return events


def parse_mouse(text: str, where: str = "--mouse") -> list[Event]:
    """The events of a --mouse script (module docstring)."""
    events = []
    for token in text.replace(";", " ").split():
        parts = token.split(",")
        head = parts[0].lower()
        if head in ("drag", "move"):
            if len(parts) != 3:
                raise InputError(f"mouse event {token!r}; expected {head},X,Y", where=where)
            x, y = _xy(parts[1:], token, where)
            events.append(Event(head, None, x, y))
            continue
        if head not in BUTTONS or len(parts) not in (3, 4):
            raise InputError(f"mouse event {token!r}; expected BUTTON,X,Y or BUTTON,X,Y,down|up "
                             "(BUTTON: left, middle, right, wheelup, wheeldown), drag,X,Y or "
                             "move,X,Y", where=where)
        x, y = _xy(parts[1:3], token, where)
        state = parts[3].lower() if len(parts) == 4 else "click"
        if state not in ("click", "down", "up"):
            raise InputError(f"mouse event {token!r}: {parts[3]!r}; expected down or up",
                             where=where)
        events.append(Event(state, BUTTONS[head], x, y))
    return events


def _xy(parts: list[str], token: str, where: str) -> tuple[int, int]:
    try:
        x, y = (int(v) for v in parts)
    except ValueError:
        raise InputError(f"mouse event {token!r}: x and y must be whole numbers (window "
                         "pixels from the top left)", where=where) from None
    return x, y
