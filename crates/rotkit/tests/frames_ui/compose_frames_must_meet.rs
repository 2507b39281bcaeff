// ^World_Base R * ^Wrist_Tool R: Base and Wrist do not meet.
use rotkit::frames::Rot;
rotkit::frame!(World, Base, Wrist, Tool);

fn main() {
    let world_base: Rot<World, Base> = Rot::aligned();
    let wrist_tool: Rot<Wrist, Tool> = Rot::aligned();
    let _ = world_base * wrist_tool;
}
