# Owns the "Lightscope results" collection: every result object lives there, found again by
# name and updated in place on each event (replaced, never duplicated), and hidden from renders
# so that Send scene (renderable objects only) does not send results back to the server.
import bpy

COLLECTION = "Lightscope results"
TAG = "lightscope_result"  # custom property: which tool (Empty name) a result belongs to


def collection(scene):
    coll = bpy.data.collections.get(COLLECTION)
    if coll is None:
        coll = bpy.data.collections.new(COLLECTION)
    if coll.name not in scene.collection.children:
        scene.collection.children.link(coll)
    return coll


def result_object(scene, name, make_data, owner):
    """The result object `name` (created in the collection with make_data(name) when missing),
    tagged as belonging to the tool Empty `owner`."""
    obj = bpy.data.objects.get(name)
    if obj is None:
        obj = bpy.data.objects.new(name, make_data(name))
        obj.hide_render = True
        obj[TAG] = owner
        collection(scene).objects.link(obj)
    return obj


def remove_object(obj):
    """Deletes a result object with its datablock."""
    data = obj.data
    bpy.data.objects.remove(obj)
    if data is not None and data.users == 0:
        bpy.data.batch_remove([data])


def objects_of(owner, prefix=""):
    """Result objects of the tool Empty `owner` whose names start with `prefix`."""
    coll = bpy.data.collections.get(COLLECTION)
    if coll is None:
        return []
    return [o for o in coll.objects if o.get(TAG) == owner and o.name.startswith(prefix)]


def clear():
    """Removes every result object (a new session starts from nothing)."""
    coll = bpy.data.collections.get(COLLECTION)
    if coll is not None:
        for obj in list(coll.objects):
            remove_object(obj)
