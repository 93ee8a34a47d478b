// Owns the tools both page benchmarks turn on in the demo session: a sphere probe in the glass
// sphere's caustic, a 64³ volume box around the scene and an emitter of up to 1,000 particles.
// Resolves with the session's id.
export async function addReviewTools(sessions) {
  const { sessions: [session] } = await sessions.call('ListSessions', {});
  const id = session.session_id;
  await sessions.call('AddProbe', { session_id: id, probe: { sphere: { centre: { x: 0.53, y: 0.09, z: 0.4 }, radius: 0.08 } } });
  await sessions.call('AddVolume', { session_id: id, volume: { resolution: 64 } });
  await sessions.call('AddEmitter', { session_id: id, emitter: {
    centre: { x: 0, y: 1, z: 0 }, radius: 0.3, spawn_per_step: 100, max_particles: 1000, follow_reflections: true } });
  return id;
}
