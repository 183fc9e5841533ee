pub mod lecture_frames;
